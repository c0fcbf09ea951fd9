// SPDX-License-Identifier: Apache-2.0
// streak-ingest and streak-graph in one test process, each on its own participant, over loopback
// on a private domain, fed synthetic households: every sample that arrives over DDS must equal the
// one the scene library computes directly (none lost, none reordered, day and session boundaries
// intact, each day's last state marked as its end), and bad rows mixed into the input are rejected
// and reported while the rest arrives. An ingest stopped while it waits for a model ends its
// stream there: no empty test day, no session end.
#include <fstream>
#include <sstream>

#include "dds_test_support.hpp"
#include "graph_service.hpp"
#include "ingest_service.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/dataset.hpp"
#include "synthetic_fixture.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 117;
constexpr int kStopDomain = 195;

// Appends `lines` to a day file after its line `after_line` (1-based, the header is line 1).
void insert_lines(const std::filesystem::path& file, int after_line,
                  const std::vector<std::string>& lines) {
  std::ifstream in(file);
  std::vector<std::string> content;
  for (std::string line; std::getline(in, line);) content.push_back(line);
  in.close();
  content.insert(content.begin() + after_line, lines.begin(), lines.end());
  std::ofstream out(file, std::ios::trunc);
  for (const auto& line : content) out << line << '\n';
}

// Field `column` of line `line_number` (1-based) of a CSV file.
std::string field_at(const std::filesystem::path& file, int line_number, int column) {
  std::ifstream in(file);
  std::string line;
  for (int i = 0; i < line_number && std::getline(in, line); ++i) {
  }
  std::stringstream fields(line);
  std::string field;
  for (int i = 0; i <= column && std::getline(fields, field, ','); ++i) {
  }
  return field;
}

class IngestGraphTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto dataset = testing::write_synthetic(clean_.path(), 2, 3, 1);
    ASSERT_TRUE(testing::write_synthetic(dirty_.path(), 2, 3, 1).ok());
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    expected_ = std::move(*dataset);
  }

  testing::TempDir clean_;
  testing::TempDir dirty_;
  scene::Dataset expected_;
};

TEST_F(IngestGraphTest, SamplesOverDdsEqualTheLibraryAndBadRowsAreRejected) {
  // Three rows breaking a rule in household1's second training day, right after its first move
  // (at time T): an unknown object id, a room given a parent, and a row whose time goes
  // backwards; then two malformed rows (one column; a time that is not a number), and a
  // truncated last line in its third day. Each is rejected on its own: the household and the
  // rest of its days go through unchanged.
  const auto day_file = dirty_.path() / "household1" / "train" / "001.csv";
  const std::string first_time = field_at(day_file, 2, 0);
  int first_move_line = 2;
  while (field_at(day_file, first_move_line, 0) == first_time) ++first_move_line;
  const std::string move_time = field_at(day_file, first_move_line, 0);
  const std::string object = field_at(day_file, first_move_line, 1);
  const std::string location = field_at(day_file, first_move_line, 3);
  const auto& vocabulary = expected_.vocabulary;
  std::int32_t room_id = 0;
  for (const auto& node : vocabulary.nodes()) {
    if (vocabulary.is_room(*vocabulary.index_of(node.id))) room_id = node.id;
  }
  const std::string earlier = std::to_string(std::stod(move_time) - 0.25);
  insert_lines(
      day_file, first_move_line,
      {move_time + ",987654,INSIDE," + location,
       move_time + "," + std::to_string(room_id) + ",ON," + location,
       earlier + "," + object + ",ON," + location, "garbage", "abc," + object + ",ON," + location});
  const auto third_day = dirty_.path() / "household1" / "train" / "002.csv";
  std::ofstream(third_day, std::ios::app) << "400.5,3";  // no newline: a cut-off write
  int third_day_lines = 0;
  {
    std::ifstream in(third_day);
    for (std::string line; std::getline(in, line);) ++third_day_lines;
  }

  auto graph_ctx = testing::loopback_context(kDomain, "test-graph");
  auto ingest_ctx = testing::loopback_context(kDomain, "test-ingest");
  auto probe_ctx = testing::loopback_context(kDomain, "test-probe");
  ASSERT_TRUE(graph_ctx && ingest_ctx && probe_ctx);
  Collector<msg::TrainingSamplePubSubType> samples(*probe_ctx, dds::topics::kSamples);
  Collector<msg::SessionEventPubSubType> events(*probe_ctx, dds::topics::kSampleEvents);
  Collector<msg::RejectPubSubType> rejects(*probe_ctx, dds::topics::kRejects);
  Collector<msg::GraphStatePubSubType> states(*probe_ctx, dds::topics::kGraphStates);

  services::GraphConfig graph_config;
  graph_config.data_dir = dirty_.path();
  graph_config.sample_window = 0;  // no buffer and no predictor here
  graph_config.state_window = 0;
  auto graph = services::GraphService::create(*graph_ctx, graph_config);
  ASSERT_TRUE(graph.ok()) << graph.error().message;
  testing::Background graph_thread(**graph);

  services::IngestConfig ingest_config;
  ingest_config.data_dir = dirty_.path();
  auto sut = services::IngestService::create(*ingest_ctx, ingest_config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  // Observations are volatile and in-process delivery does not resend: both ends must match.
  ASSERT_TRUE(wait_until([&] {
    return samples.matched() > 0 && events.matched() > 0 && (*graph)->n_observation_writers() > 0;
  }));
  const std::atomic<bool> never{false};
  ASSERT_TRUE((*sut)->run(never).ok());

  auto session_ends = [&] {
    int n = 0;
    for (const auto& event : events.items()) n += event.kind() == msg::SESSION_END;
    return n;
  };
  ASSERT_TRUE(wait_until([&] { return session_ends() == 2; }));
  EXPECT_EQ((*sut)->n_rejected(), 6u);
  ASSERT_TRUE(wait_until([&] { return rejects.size() == 6; }));
  const auto reported = rejects.items();
  // Malformed rows are reported as their day begins, rule breaks as they are offered.
  const std::string skipped[] = {
      "row skipped: " + day_file.string() + ":" + std::to_string(first_move_line + 4) +
          ": expected 4 columns, got 1",
      "row skipped: " + day_file.string() + ":" + std::to_string(first_move_line + 5) +
          ": column time_min: 'abc' is not a number"};
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(reported[i].source(), day_file.string());
    EXPECT_EQ(reported[i].reason(), skipped[i]);
  }
  const char* reasons[] = {"unknown object id 987654", "given a parent", "time goes backwards"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NE(reported[2 + i].source().find("001.csv:" + std::to_string(first_move_line + 1 + i)),
              std::string::npos)
        << reported[2 + i].source();
    EXPECT_NE(reported[2 + i].reason().find(reasons[i]), std::string::npos)
        << reported[2 + i].reason();
  }
  EXPECT_EQ(reported[5].reason(),
            "row skipped: " + third_day.string() + ":" + std::to_string(third_day_lines) +
                ": truncated last line (no trailing newline, 2 of 4 columns)");
  EXPECT_EQ((*graph)->n_rejected(), 0u);

  // Every sample, in order, per household: train days then test days.
  const auto received = samples.items();
  std::size_t next = 0;
  std::uint64_t previous_seq = 0;
  for (const auto& household : expected_.households) {
    for (const auto* days : {&household.train, &household.test}) {
      for (const auto& day : *days) {
        for (std::size_t i = 0; i < day.samples.size(); ++i, ++next) {
          ASSERT_LT(next, received.size()) << "samples lost";
          const auto& message = received[next];
          EXPECT_GT(message.seq(), previous_seq) << "reordered";
          previous_seq = message.seq();
          EXPECT_EQ(message.household(), household.name);
          EXPECT_EQ(message.day(), day.index);
          EXPECT_EQ(message.index_in_day(), i);
          auto sample = dds::from_msg(message, static_cast<std::size_t>(vocabulary.size()));
          ASSERT_TRUE(sample.ok());
          EXPECT_EQ(sample->time_min, day.samples[i].time_min);
          EXPECT_EQ(sample->before, day.samples[i].before);
          EXPECT_EQ(sample->after, day.samples[i].after);
        }
      }
    }
  }
  EXPECT_EQ(next, received.size()) << "unexpected extra samples";

  // Day boundaries: each DAY_END closes exactly its day's samples.
  std::vector<std::uint32_t> day_counts;
  for (const auto& event : events.items()) {
    if (event.kind() == msg::DAY_END) day_counts.push_back(event.n_items());
  }
  std::vector<std::uint32_t> expected_counts;
  for (const auto& household : expected_.households) {
    for (const auto* days : {&household.train, &household.test}) {
      for (const auto& day : *days)
        expected_counts.push_back(static_cast<std::uint32_t>(day.samples.size()));
    }
  }
  EXPECT_EQ(day_counts, expected_counts);

  // One state per tick, a day's samples + 1, and exactly each day's last one marks its end.
  std::size_t n_ticks = 0;
  for (const std::uint32_t n : expected_counts) n_ticks += n + 1;
  ASSERT_TRUE(wait_until([&] { return states.size() >= n_ticks; }));
  std::vector<std::uint32_t> ticks_to_day_end;
  std::uint32_t n_open = 0;
  for (const auto& state : states.items()) {
    ++n_open;
    if (state.day_end()) {
      ticks_to_day_end.push_back(n_open - 1);
      n_open = 0;
    }
  }
  EXPECT_EQ(n_open, 0u) << "ticks after the last day's end";
  EXPECT_EQ(ticks_to_day_end, expected_counts);
  graph_thread.stop();
  EXPECT_TRUE(graph_thread.ok());
}

// It waits for model 1 with no trainer on the domain: a snapshot of a session the two-household
// stream does not have (a forged version past it, whose version is its session + 1) is rejected
// and not taken as out, and a stop ends the wait with nothing more published.
TEST_F(IngestGraphTest, AnIngestStoppedWhileItWaitsForAModelPublishesNothingMore) {
  auto graph_ctx = testing::loopback_context(kStopDomain, "test-graph");
  auto ingest_ctx = testing::loopback_context(kStopDomain, "test-ingest");
  auto probe_ctx = testing::loopback_context(kStopDomain, "test-probe");
  ASSERT_TRUE(graph_ctx && ingest_ctx && probe_ctx);
  Collector<msg::SessionEventPubSubType> events(*probe_ctx, dds::topics::kSessionEvents);
  Collector<msg::ObservationPubSubType> observations(*probe_ctx, dds::topics::kObservations);
  Collector<msg::RejectPubSubType> rejects(*probe_ctx, dds::topics::kRejects);
  auto snapshots =
      dds::Writer<msg::ModelSnapshotPubSubType>::create(*probe_ctx, dds::topics::kModelSnapshots);
  ASSERT_TRUE(snapshots.ok()) << snapshots.error().message;
  services::GraphConfig graph_config;
  graph_config.data_dir = clean_.path();
  graph_config.sample_window = 0;
  graph_config.state_window = 0;
  auto graph = services::GraphService::create(*graph_ctx, graph_config);
  ASSERT_TRUE(graph.ok()) << graph.error().message;
  testing::Background graph_thread(**graph);
  services::IngestConfig ingest_config;
  ingest_config.data_dir = clean_.path();
  ingest_config.await_model = true;
  auto sut = services::IngestService::create(*ingest_ctx, ingest_config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  ASSERT_TRUE(wait_until([&] {
    return events.matched() > 0 && observations.matched() > 0 &&
           (*graph)->n_observation_writers() > 0;
  }));
  msg::ModelSnapshot forged;
  forged.version(60'000);
  forged.session(59'999);
  ASSERT_TRUE((*snapshots)->write(forged).ok());
  ASSERT_TRUE(wait_until([&] { return rejects.size() == 1; }));
  EXPECT_NE(rejects.items()[0].reason().find("the stream has 2 sessions"), std::string::npos)
      << rejects.items()[0].reason();
  {
    testing::Background ingest_thread(**sut);
    ASSERT_TRUE(wait_until([&] {
      const auto items = events.items();
      return !items.empty() && items.back().kind() == msg::TRAIN_END;
    }));
    ingest_thread.stop();
    EXPECT_TRUE(ingest_thread.ok());
  }
  // Once all it published (observations and events) arrived, the last is still the end of
  // household0's training days.
  ASSERT_TRUE(
      wait_until([&] { return observations.size() + events.size() == (*sut)->n_published(); }));
  const auto items = events.items();
  EXPECT_EQ(items.back().kind(), msg::TRAIN_END);
  EXPECT_EQ(items.back().session(), 0);
  for (const auto& event : items) EXPECT_NE(event.kind(), msg::SESSION_END);
}

}  // namespace
}  // namespace streak
