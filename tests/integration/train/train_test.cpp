// SPDX-License-Identifier: Apache-2.0
// streak-train in a test process over loopback (domain 205): what waits for training is bounded.
// Training-set chunks of a session far ahead of the trained ones, or announcing more chunks than
// any set has, are rejected with the reason on streak/rejects and nothing of them is kept; the
// service keeps running and then trains a genuine set.
#include "dds_test_support.hpp"
#include "streak/dds/wire.hpp"
#include "synthetic_fixture.hpp"
#include "train_service.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 205;

TEST(TrainServiceTest, FarSessionsAndHugeChunkCountsAreRejectedAndAGenuineSetTrains) {
  testing::TempDir dir;
  auto dataset = testing::write_synthetic(dir.path() / "data", 1, 1, 0);
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  auto probe = testing::loopback_context(kDomain, "test-probe");
  auto train_ctx = testing::loopback_context(kDomain, "test-train");
  ASSERT_TRUE(probe && train_ctx);
  Collector<msg::RejectPubSubType> rejects(*probe, dds::topics::kRejects);
  Collector<msg::ModelSnapshotPubSubType> snapshots(*probe, dds::topics::kModelSnapshots);
  auto sets = dds::Writer<msg::TrainingSetPubSubType>::create(*probe, dds::topics::kTrainingSets);
  ASSERT_TRUE(sets.ok()) << sets.error().message;
  services::TrainServiceConfig config;
  config.data_dir = (dir.path() / "data").string();
  config.checkpoint_dir = dir.path() / "checkpoints";
  config.training.n_epochs = 1;
  auto sut = services::TrainService::create(*train_ctx, config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  testing::Background thread(**sut);
  ASSERT_TRUE((*sets)->wait_for_readers(1, std::chrono::seconds(30)));

  // The first day's samples as session 0's whole set, in one chunk.
  msg::TrainingSet genuine;
  genuine.session(0);
  genuine.household(dataset->households[0].name);
  genuine.chunk(0);
  genuine.n_chunks(1);
  for (const scene::Sample& sample : dataset->households[0].train[0].samples) {
    msg::WeightedSample weighted;
    weighted.source_session(0);
    weighted.day(0);
    weighted.index_in_day(static_cast<std::uint32_t>(genuine.samples().size()));
    weighted.time_min(sample.time_min);
    weighted.before(dds::to_wire(sample.before));
    weighted.after(dds::to_wire(sample.after));
    weighted.weight(1.0F);
    genuine.samples().push_back(std::move(weighted));
  }
  genuine.n_samples(static_cast<std::uint32_t>(genuine.samples().size()));
  msg::TrainingSet far_ahead = genuine;
  far_ahead.session(5000);
  msg::TrainingSet huge_count = genuine;
  huge_count.n_chunks(1U << 20);
  ASSERT_TRUE((*sets)->write(far_ahead).ok());
  ASSERT_TRUE((*sets)->write(huge_count).ok());
  ASSERT_TRUE(wait_until([&] { return rejects.size() == 2; }));
  const auto reported = rejects.items();
  EXPECT_NE(reported[0].reason().find("more than 1024 sessions ahead of the 0 trained"),
            std::string::npos)
      << reported[0].reason();
  EXPECT_NE(reported[1].reason().find("1048576 chunks, more than 65536"), std::string::npos)
      << reported[1].reason();

  ASSERT_TRUE((*sets)->write(genuine).ok());
  ASSERT_TRUE(wait_until([&] { return snapshots.size() == 1; }, std::chrono::seconds(120)));
  EXPECT_EQ(snapshots.items()[0].version(), 1U);
  EXPECT_EQ((*sut)->n_completed_sessions(), 1);
  thread.stop();
  EXPECT_TRUE(thread.ok());
}

}  // namespace
}  // namespace streak
