// SPDX-License-Identifier: Apache-2.0
// The five services in one test process, each on its own participant, over loopback on a private
// domain, on a small synthetic stream of three sessions: no sample lost or duplicated, the memory
// per session equals the quotas, one model version per session, a prediction for every state tick,
// and the final weights equal, bit for bit, those of the offline learning core (StrategyRunner on
// the same data, seed and settings), also with DDS Security on (each service with its own
// identity, certificates made at test time). Bad samples and curation features on the wire are
// rejected and counted.
#include <cmath>
#include <ostream>

#include "buffer_service.hpp"
#include "dds_test_support.hpp"
#include "graph_service.hpp"
#include "ingest_service.hpp"
#include "offline_learning.hpp"
#include "predict_service.hpp"
#include "security_fixture.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/dataset.hpp"
#include "synthetic_fixture.hpp"
#include "train_service.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 121;

// A preset as streak-train --strategy PRESET --epochs 2 --seed 3 runs it.
learn::StrategyConfig small_config(const char* preset = "streak") {
  learn::StrategyConfig config = *learn::strategy_preset(preset);
  config.n_epochs = 2;
  config.seed = 3;
  return config;
}

// Every option that crosses the wire or depends on what does: the buffer's weights (as replay
// frequencies), its seeded selection, the seeded replay draws and shuffle, the teacher, the
// Fisher rules and scale, Adam reset.
learn::StrategyConfig every_option_config() {
  learn::StrategyConfig config = small_config("streak-paper");
  config.buffer.selection = learn::SelectionRule::kRandom;
  config.replay.weighting = learn::ReplayWeighting::kFrequency;
  config.replay.placement = learn::ReplayPlacement::kShuffled;
  config.replay.distill = 0.5;
  config.consolidation.fisher_mode = learn::FisherMode::kPerSession;
  config.consolidation.fisher_data = learn::FisherData::kNewSamples;
  config.consolidation.fisher_scale = learn::FisherScale::kMeanOne;
  config.reset_adam = true;
  return config;
}

struct PipelineCase {
  const char* name;
  learn::StrategyConfig config;
  int domain;
  bool secured = false;  // DDS Security: each participant with the identity of its role
};
// gtest (and ctest's test names) print a case by its name, not its bytes.
void PrintTo(const PipelineCase& c, std::ostream* os) { *os << c.name; }

class PipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto dataset = testing::write_synthetic(dir_.path() / "data", 3, 2, 1);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    dataset_ = std::move(*dataset);
  }

  std::string data() const { return (dir_.path() / "data").string(); }

  testing::TempDir dir_;
  scene::Dataset dataset_;
};

class PipelineStrategyTest : public PipelineTest,
                             public ::testing::WithParamInterface<PipelineCase> {};

TEST_P(PipelineStrategyTest, FiveServicesMatchTheOfflineLearningCore) {
  const learn::StrategyConfig& config = GetParam().config;
  const int domain = GetParam().domain;
  std::filesystem::path security;
  if (GetParam().secured) {
    security = dir_.path() / "security";
    const Status made = testing::make_certs(security);
    ASSERT_TRUE(made.ok()) << made.error().message;
  }
  auto probe = testing::participant(domain, security, "echo");  // the observer reads everything
  ASSERT_TRUE(probe);
  Collector<msg::ModelSnapshotPubSubType> snapshots(*probe, dds::topics::kModelSnapshots);
  Collector<msg::RelocationPredictionPubSubType> predictions(*probe, dds::topics::kPredictions);
  Collector<msg::RejectPubSubType> rejects(*probe, dds::topics::kRejects);
  Collector<msg::SessionEventPubSubType> sample_events(*probe, dds::topics::kSampleEvents);

  std::vector<std::unique_ptr<dds::ServiceContext>> contexts;
  auto context = [&](const char* name) -> dds::ServiceContext& {
    contexts.push_back(testing::participant(domain, security, name));
    return *contexts.back();
  };
  services::BufferServiceConfig buffer_config;
  buffer_config.data_dir = data();
  buffer_config.db_path = (dir_.path() / "buffer.db").string();
  buffer_config.strategy = config.strategy;
  buffer_config.buffer = config.buffer;
  buffer_config.seed = config.seed;
  auto buffer = services::BufferService::create(context("buffer"), buffer_config);
  ASSERT_TRUE(buffer.ok()) << buffer.error().message;
  services::TrainServiceConfig train_config;
  train_config.data_dir = data();
  train_config.checkpoint_dir = dir_.path() / "checkpoints";
  train_config.training = config;
  auto train = services::TrainService::create(context("train"), train_config);
  ASSERT_TRUE(train.ok()) << train.error().message;
  services::PredictConfig predict_config;
  predict_config.data_dir = data();
  auto predict = services::PredictService::create(context("predict"), predict_config);
  ASSERT_TRUE(predict.ok()) << predict.error().message;
  services::GraphConfig graph_config;
  graph_config.data_dir = data();
  graph_config.state_readers.n_readers = 1;  // the predictor: a prediction for every tick
  auto graph = services::GraphService::create(context("graph"), graph_config);
  ASSERT_TRUE(graph.ok()) << graph.error().message;
  services::IngestConfig ingest_config;
  ingest_config.data_dir = data();
  ingest_config.await_model = true;
  auto sut = services::IngestService::create(context("ingest"), ingest_config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;

  testing::Background buffer_thread(**buffer);
  testing::Background train_thread(**train);
  testing::Background predict_thread(**predict);
  testing::Background graph_thread(**graph);
  // State ticks and predictions are volatile: both ends of both hops must have matched before
  // the first tick, or a tick published in between is lost to the reader that did not match yet.
  ASSERT_TRUE(wait_until([&] {
    return (*graph)->n_observation_writers() > 0 && (*predict)->n_state_writers() > 0 &&
           (*predict)->n_prediction_readers() > 0 && predictions.matched() > 0;
  }));
  const std::atomic<bool> never{false};
  ASSERT_TRUE((*sut)->run(never).ok());
  ASSERT_TRUE(wait_until([&] { return snapshots.size() >= 3; }, std::chrono::seconds(300)));
  // The graph service is done once it closed the three sessions (its ticks come before).
  ASSERT_TRUE(wait_until([&] {
    int n = 0;
    for (const auto& event : sample_events.items()) n += event.kind() == msg::SESSION_END;
    return n == 3;
  }));
  graph_thread.stop();
  std::uint64_t n_ticks = 0;
  for (const auto& [name, counts] : (*graph)->counts()) n_ticks += counts.n_ticks;
  ASSERT_TRUE(wait_until([&] { return n_ticks > 0 && predictions.size() >= n_ticks; }))
      << predictions.size() << " predictions for " << n_ticks << " ticks; first "
      << (predictions.size() ? predictions.items().front().household() + " tick " +
                                   std::to_string(predictions.items().front().tick())
                             : std::string("none"));
  // The buffer curates M_2 after the last model; wait for it.
  ASSERT_TRUE(wait_until([&] {
    auto log = (*buffer)->store().memory_log();
    return log.ok() && !log->empty() && log->back().after_session == 2;
  }));
  buffer_thread.stop();
  train_thread.stop();
  predict_thread.stop();
  EXPECT_TRUE(buffer_thread.ok() && train_thread.ok() && predict_thread.ok() && graph_thread.ok());
  EXPECT_EQ(rejects.size(), 0u);

  // No sample lost or duplicated: the store holds exactly the library's samples.
  std::vector<std::int64_t> session_sizes;
  for (std::size_t k = 0; k < dataset_.households.size(); ++k) {
    const auto& household = dataset_.households[k];
    std::int64_t n_train = 0;
    for (const auto& day : household.train)
      n_train += static_cast<std::int64_t>(day.samples.size());
    session_sizes.push_back(n_train);
    auto stored =
        (*buffer)->store().load_samples(static_cast<std::int32_t>(k), scene::Split::kTrain);
    ASSERT_TRUE(stored.ok());
    ASSERT_EQ(static_cast<std::int64_t>(stored->size()), n_train);
    for (const auto& sample : *stored) {
      const auto& expected = household.train[static_cast<std::size_t>(sample.key.day)]
                                 .samples[static_cast<std::size_t>(sample.key.index)];
      EXPECT_EQ(sample.sample.before, expected.before);
      EXPECT_EQ(sample.sample.after, expected.after);
      EXPECT_EQ(sample.sample.time_min, expected.time_min);
    }
  }

  // Memory rows per session equal the quotas after every session.
  auto log = (*buffer)->store().memory_log();
  ASSERT_TRUE(log.ok());
  ASSERT_EQ(log->size(), 6u);  // after 0: {0}; after 1: {0, 1}; after 2: {0, 1, 2}
  for (const auto& row : *log) {
    EXPECT_EQ(row.n_kept, learn::buffer_quota(buffer_config.buffer,
                                              session_sizes[static_cast<std::size_t>(row.session)],
                                              row.after_session - row.session + 1))
        << "after session " << row.after_session << ", session " << row.session;
  }

  // One model version per session.
  const auto models = snapshots.items();
  ASSERT_EQ(models.size(), 3u);
  for (std::uint32_t v = 0; v < 3; ++v) EXPECT_EQ(models[v].version(), v + 1);

  // A prediction for every state tick the graph service published.
  std::uint64_t n_tick_predictions = 0;
  for (const auto& prediction : predictions.items())
    n_tick_predictions += prediction.request_id() == 0;
  EXPECT_GT(n_ticks, 0u);
  EXPECT_EQ(n_tick_predictions, n_ticks);

  // The offline learning core on the same data, seed and settings.
  testing::OfflineLearning offline;
  testing::learn_offline(dataset_, config, offline);
  if (HasFatalFailure()) return;
  const Eigen::VectorXf& expected = offline.runner->model().params();
  const auto& pipeline = models.back().parameters();
  ASSERT_EQ(static_cast<Eigen::Index>(pipeline.size()), expected.size());
  for (Eigen::Index i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(pipeline[static_cast<std::size_t>(i)], expected[i]) << "parameter " << i;
  }
  testing::expect_same_memory(offline.memory, (*buffer)->store());
}

INSTANTIATE_TEST_SUITE_P(
    Strategies, PipelineStrategyTest,
    ::testing::Values(PipelineCase{"streak", small_config("streak"), kDomain},
                      PipelineCase{"streak_paper", small_config("streak-paper"), 141},
                      PipelineCase{"every_option", every_option_config(), 142},
                      PipelineCase{"streak_secured", small_config("streak"), 143, true}),
    [](const ::testing::TestParamInfo<PipelineCase>& param_info) { return param_info.param.name; });

TEST_F(PipelineTest, BadSamplesOnTheWireAreRejectedAndTheBufferKeepsRunning) {
  auto probe = testing::loopback_context(kDomain + 1, "probe");
  auto buffer_ctx = testing::loopback_context(kDomain + 1, "buffer");
  ASSERT_TRUE(probe && buffer_ctx);
  Collector<msg::RejectPubSubType> rejects(*probe, dds::topics::kRejects);
  auto writer = dds::Writer<msg::TrainingSamplePubSubType>::create(*probe, dds::topics::kSamples);
  ASSERT_TRUE(writer.ok());
  services::BufferServiceConfig config;
  config.data_dir = data();
  config.db_path = (dir_.path() / "bad.db").string();
  auto sut = services::BufferService::create(*buffer_ctx, config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  testing::Background thread(**sut);
  ASSERT_TRUE((*writer)->wait_for_readers(1, std::chrono::seconds(30)));

  const auto& sample = dataset_.households[0].train[0].samples[0];
  const auto n = static_cast<std::int16_t>(dataset_.vocabulary.size());
  auto message_of = [&](std::uint32_t index) {
    msg::TrainingSample message;
    message.household("household0");
    message.session(0);
    message.day(0);
    message.index_in_day(index);
    message.time_min(sample.time_min);
    message.before(dds::to_wire(sample.before));
    message.after(dds::to_wire(sample.after));
    return message;
  };
  msg::TrainingSample out_of_range = message_of(0);
  out_of_range.after()[3] = n;  // node index N does not exist
  msg::TrainingSample too_short = message_of(1);
  too_short.before().pop_back();
  ASSERT_TRUE((*writer)->write(out_of_range).ok());
  ASSERT_TRUE((*writer)->write(too_short).ok());
  ASSERT_TRUE((*writer)->write(message_of(2)).ok());
  // Forged keys (the robustness issue's table): each once created a session row that stalled
  // the buffer's session loop for good.
  msg::TrainingSample negative_session = message_of(3);
  negative_session.session(-7);
  msg::TrainingSample negative_day = message_of(4);
  negative_day.day(-5);
  msg::TrainingSample nan_time = message_of(5);
  nan_time.time_min(std::nan(""));
  msg::TrainingSample other_household = message_of(6);
  other_household.household("household9");
  for (const auto* forged : {&negative_session, &negative_day, &nan_time, &other_household}) {
    ASSERT_TRUE((*writer)->write(*forged).ok());
  }

  ASSERT_TRUE(wait_until([&] { return rejects.size() == 6; }));
  const auto reported = rejects.items();
  EXPECT_NE(reported[0].reason().find("outside"), std::string::npos) << reported[0].reason();
  EXPECT_NE(reported[1].reason().find("entries"), std::string::npos) << reported[1].reason();
  EXPECT_NE(reported[2].reason().find("session -7 outside"), std::string::npos)
      << reported[2].reason();
  EXPECT_NE(reported[3].reason().find("day -5 outside"), std::string::npos) << reported[3].reason();
  EXPECT_NE(reported[4].reason().find("time nan outside"), std::string::npos)
      << reported[4].reason();
  EXPECT_NE(reported[5].reason().find("session 0 is household0's, not household9's"),
            std::string::npos)
      << reported[5].reason();
  ASSERT_TRUE(wait_until([&] {
    auto count = (*sut)->store().count_samples(0, scene::Split::kTrain);
    return count.ok() && *count == 1;
  }));
  EXPECT_EQ((*sut)->n_rejected(), 6u);
  auto sessions = (*sut)->store().sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), 1u) << "a rejected sample creates no session";
  EXPECT_EQ((*sessions)[0].household, "household0");
  thread.stop();
  EXPECT_TRUE(thread.ok());
}

// Curation features from the trainer: one of the wrong length and one with a NaN (it would sort
// anywhere in the ranking) are rejected with the reason, and nothing of them is stored.
TEST_F(PipelineTest, BadCurationFeaturesAreRejectedAndNotStored) {
  constexpr int kFeatureDomain = 206;
  auto probe = testing::loopback_context(kFeatureDomain, "probe");
  auto buffer_ctx = testing::loopback_context(kFeatureDomain, "buffer");
  ASSERT_TRUE(probe && buffer_ctx);
  Collector<msg::RejectPubSubType> rejects(*probe, dds::topics::kRejects);
  auto writer =
      dds::Writer<msg::SampleFeaturesPubSubType>::create(*probe, dds::topics::kSampleFeatures);
  ASSERT_TRUE(writer.ok());
  services::BufferServiceConfig config;
  config.data_dir = data();
  config.db_path = (dir_.path() / "features.db").string();
  auto sut = services::BufferService::create(*buffer_ctx, config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  testing::Background thread(**sut);
  ASSERT_TRUE((*writer)->wait_for_readers(1, std::chrono::seconds(30)));

  msg::SampleFeatures features;
  features.session(0);
  features.n_chunks(1);
  features.n_features(2);
  msg::SampleFeature short_row;
  short_row.feature(std::vector<float>(model::kFeatureLength - 1, 0.5F));
  msg::SampleFeature nan_row;
  nan_row.index_in_day(1);
  nan_row.feature(std::vector<float>(model::kFeatureLength, 0.5F));
  nan_row.feature()[7] = std::nanf("");
  features.features({short_row, nan_row});
  ASSERT_TRUE((*writer)->write(features).ok());
  ASSERT_TRUE(wait_until([&] { return rejects.size() == 2; }));
  const auto reported = rejects.items();
  EXPECT_NE(reported[0].reason().find("feature of length 53, expected 54"), std::string::npos)
      << reported[0].reason();
  EXPECT_NE(reported[1].reason().find("feature value 7 is not finite"), std::string::npos)
      << reported[1].reason();
  auto stored = (*sut)->store().count_features(0);
  ASSERT_TRUE(stored.ok()) << stored.error().message;
  EXPECT_EQ(*stored, 0);
  thread.stop();
  EXPECT_TRUE(thread.ok());
}

}  // namespace
}  // namespace streak
