// SPDX-License-Identifier: Apache-2.0
// Live mode through streak-ingest and streak-graph, each on its own participant over loopback: a
// robot publishes what it sees of a synthetic household (stamped by its clock, nothing else) and
// its clock; the samples that arrive over DDS must equal those the scene library makes from the
// same input (LiveDays + LiveRecorder + assemble_day), bad and late reports are rejected with
// the reason, a clock tick waits for the observations it names (and not for good for lost ones),
// a far-future clock tick is refused unless the robot's next inputs confirm the leap, and a live
// ingest restarted from its input log continues the same stream.
#include <optional>

#include <gmock/gmock.h>

#include "dds_test_support.hpp"
#include "graph_service.hpp"
#include "ingest_service.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/live_recorder.hpp"
#include "synthetic_fixture.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 164;  // and kDomain + 1
constexpr int kClockDomain = 185;
constexpr int kJumpDomain = 193;
constexpr double kMonday = 1799020800.0;  // 2027-01-04 00:00 UTC
constexpr double kDay = 86400.0;

// Every row of the household's first n_days training days as a robot's reports on consecutive
// calendar days from kMonday (the dataset's first rows of a day included: reports of a place the
// robot already believes are no rows).
std::vector<scene::RobotReport> reports_of(const std::vector<scene::DayLog>& logs, int n_days) {
  std::vector<scene::RobotReport> out;
  for (int d = 0; d < n_days; ++d) {
    for (const auto& row : logs[static_cast<std::size_t>(d)].observations) {
      out.push_back({"household0", kMonday + d * kDay + row.time_min * 60.0, row.object_id,
                     row.relation, row.location_id});
    }
  }
  return out;
}

msg::RobotObservation to_msg(const scene::RobotReport& report, std::uint64_t seq = 0) {
  msg::RobotObservation message;
  message.seq(seq);
  message.household(report.household);
  message.stamp_s(report.stamp_s);
  message.object_id(report.object_id);
  message.relation(dds::to_msg(report.relation));
  message.location_id(report.location_id);
  return message;
}

class LiveIngestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto dataset = testing::write_synthetic(data_.path(), 1, 3, 1);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    expected_ = std::move(*dataset);
    auto logs = scene::list_day_logs(data_.path(), "household0");
    ASSERT_TRUE(logs.ok()) << logs.error().message;
    logs_ = std::move(*logs);
    options_.days_per_session = 2;
    options_.reorder_s = 600.0;
  }

  // The samples the scene library makes of `reports` then a clock at `clock_s`, in its closed
  // days (the graph has published the open day's samples up to the clock too: a prefix).
  std::vector<scene::Sample> offline_samples(const std::vector<scene::RobotReport>& reports,
                                             double clock_s, scene::LiveRecorder& recorder) {
    auto live = scene::LiveDays::create(
        expected_.vocabulary, [this](const std::string&) { return expected_.households[0].nodes; },
        options_, recorder);
    EXPECT_TRUE(live.ok());
    for (const auto& report : reports) EXPECT_TRUE((*live)->offer(report).ok());
    EXPECT_TRUE((*live)->clock(clock_s).ok());
    std::vector<scene::Sample> samples;
    for (const auto& session : recorder.sessions()) {
      for (const auto& log : session.days) {
        if (recorder.day_open() && &log == &recorder.sessions().back().days.back()) break;
        auto day = scene::assemble_day(log, expected_.vocabulary, expected_.households[0].nodes);
        EXPECT_TRUE(day.ok()) << day.error().message;
        samples.insert(samples.end(), day->samples.begin(), day->samples.end());
      }
    }
    return samples;
  }

  // On domain: the robot's participant (its writers, and collectors of what ingest and graph
  // publish) and a graph service with no buffer and no predictor to wait for.
  void open_robot_and_graph(int domain) {
    robot_ctx_ = testing::loopback_context(domain, "test-robot");
    graph_ctx_ = testing::loopback_context(domain, "test-graph");
    ASSERT_TRUE(robot_ctx_ && graph_ctx_);
    samples_.emplace(*robot_ctx_, dds::topics::kSamples);
    events_.emplace(*robot_ctx_, dds::topics::kSampleEvents);
    rejects_.emplace(*robot_ctx_, dds::topics::kRejects);
    auto robot = dds::Writer<msg::RobotObservationPubSubType>::create(
        *robot_ctx_, dds::topics::kRawObservations);
    auto clock = dds::Writer<msg::RobotClockPubSubType>::create(*robot_ctx_, dds::topics::kClock);
    ASSERT_TRUE(robot.ok() && clock.ok());
    robot_ = std::move(*robot);
    clock_ = std::move(*clock);
    services::GraphConfig config;
    config.data_dir = data_.path();
    config.sample_window = 0;
    config.state_window = 0;
    auto graph = services::GraphService::create(*graph_ctx_, config);
    ASSERT_TRUE(graph.ok()) << graph.error().message;
    graph_ = std::move(*graph);
    graph_thread_.emplace(*graph_);
  }

  // Both ends of every hop of the robot -> ingest -> graph -> collectors path matched.
  bool matched(const services::IngestService& ingest) const {
    return wait_until([&] {
      return samples_->matched() > 0 && events_->matched() > 0 && ingest.n_raw_writers() > 0 &&
             robot_->matched() > 0 && clock_->matched() > 0 && graph_->n_observation_writers() > 0;
    });
  }

  int n_session_ends() const {
    int n = 0;
    for (const auto& event : events_->items()) n += event.kind() == msg::SESSION_END;
    return n;
  }

  services::IngestConfig ingest_config(const std::string& state) const {
    services::IngestConfig config;
    config.data_dir = data_.path();
    config.live = true;
    config.live_options = options_;
    config.state_path = state;
    return config;
  }

  static void expect_samples(const std::vector<msg::TrainingSample>& received,
                             const std::vector<scene::Sample>& expected, std::size_t n_nodes) {
    ASSERT_GE(received.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      auto sample = dds::from_msg(received[i], n_nodes);
      ASSERT_TRUE(sample.ok());
      EXPECT_EQ(sample->time_min, expected[i].time_min) << i;
      EXPECT_EQ(sample->before, expected[i].before) << i;
      EXPECT_EQ(sample->after, expected[i].after) << i;
    }
  }

  testing::TempDir data_;
  testing::TempDir state_;
  scene::Dataset expected_;
  std::vector<scene::DayLog> logs_;
  scene::LiveOptions options_;
  std::unique_ptr<dds::ServiceContext> robot_ctx_;
  std::unique_ptr<dds::ServiceContext> graph_ctx_;
  std::optional<Collector<msg::TrainingSamplePubSubType>> samples_;
  std::optional<Collector<msg::SessionEventPubSubType>> events_;
  std::optional<Collector<msg::RejectPubSubType>> rejects_;
  std::unique_ptr<dds::Writer<msg::RobotObservationPubSubType>> robot_;
  std::unique_ptr<dds::Writer<msg::RobotClockPubSubType>> clock_;
  std::unique_ptr<services::GraphService> graph_;
  std::optional<testing::Background<services::GraphService>> graph_thread_;  // stops first
};

TEST_F(LiveIngestTest, RobotReportsBecomeTheLibrarysLiveDaysAndBadOnesAreRejected) {
  open_robot_and_graph(kDomain);
  if (HasFatalFailure()) return;
  auto ingest_ctx = testing::loopback_context(kDomain, "test-ingest");
  ASSERT_TRUE(ingest_ctx);
  auto sut = services::IngestService::create(*ingest_ctx, ingest_config(""));
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  testing::Background ingest_thread(**sut);
  ASSERT_TRUE(matched(**sut));

  // Two days; in the first, a relation outside the enum (refused on the wire), an unknown
  // location id, and a report 20 minutes older than the robot's time minus the 10-minute bound.
  std::vector<scene::RobotReport> reports = reports_of(logs_, 2);
  const std::size_t middle = logs_[0].observations.size() / 2;
  scene::RobotReport unknown = reports[middle];
  unknown.location_id = 424242;
  scene::RobotReport late = reports[middle];
  late.stamp_s -= 30 * 60.0;
  reports.insert(reports.begin() + static_cast<std::ptrdiff_t>(middle) + 1, {unknown, late});
  const double end_s = kMonday + 2 * kDay + 6 * 3600.0;  // Wednesday 06:00: both days are over
  scene::LiveRecorder recorder;
  const auto expected = offline_samples(reports, end_s, recorder);
  // The two days' session is closed; Wednesday's day opened the next.
  ASSERT_EQ(recorder.sessions().size(), 2U);
  EXPECT_TRUE(recorder.sessions()[0].closed);
  EXPECT_EQ(recorder.sessions()[0].days.size(), 2U);
  ASSERT_EQ(recorder.rejects().size(), 2U);

  for (std::size_t i = 0; i < reports.size(); ++i) {
    ASSERT_TRUE(robot_->write(to_msg(reports[i])).ok());
    if (i == middle) {
      msg::RobotObservation bad = to_msg(reports[i]);
      bad.relation(static_cast<msg::Relation>(7));
      ASSERT_TRUE(robot_->write(bad).ok());
    }
  }
  ASSERT_TRUE(robot_->wait_for_acknowledgments(std::chrono::seconds(30)));
  msg::RobotClock now;
  now.stamp_s(end_s);
  ASSERT_TRUE(clock_->write(now).ok());

  ASSERT_TRUE(wait_until([&] { return n_session_ends() == 1; }));
  expect_samples(samples_->items(), expected,
                 static_cast<std::size_t>(expected_.vocabulary.size()));
  ASSERT_TRUE(wait_until([&] { return rejects_->size() == 3; }));
  std::vector<std::string> reasons;
  for (const auto& reject : rejects_->items()) reasons.push_back(reject.reason());
  EXPECT_THAT(reasons,
              ::testing::UnorderedElementsAre(::testing::HasSubstr("unknown relation value 7"),
                                              ::testing::HasSubstr("unknown location id 424242"),
                                              ::testing::HasSubstr("1200.000 s late")));
  // Two days of one session: a DAY_END per day, then TRAIN_END and SESSION_END.
  std::vector<msg::SessionEventKind> kinds;
  for (const auto& event : events_->items()) kinds.push_back(event.kind());
  EXPECT_THAT(kinds, ::testing::ElementsAre(msg::SESSION_BEGIN, msg::DAY_BEGIN, msg::DAY_END,
                                            msg::DAY_BEGIN, msg::DAY_END, msg::TRAIN_END,
                                            msg::SESSION_END, msg::SESSION_BEGIN, msg::DAY_BEGIN));
  ingest_thread.stop();
  EXPECT_TRUE(ingest_thread.ok());
}

TEST_F(LiveIngestTest, ARestartedLiveIngestReplaysItsLogAndTheStreamGoesOn) {
  open_robot_and_graph(kDomain + 1);
  if (HasFatalFailure()) return;

  const std::vector<scene::RobotReport> reports = reports_of(logs_, 3);
  const std::size_t first_day = logs_[0].observations.size();
  const std::size_t cut = first_day + logs_[1].observations.size() / 2;  // inside day 1
  const double end_s = kMonday + 3 * kDay + 6 * 3600.0;
  scene::LiveRecorder recorder;
  const auto expected = offline_samples(reports, end_s, recorder);
  const std::string state = (state_.path() / "ingest-live.sqlite").string();

  // Sends reports [from, to) to a fresh ingest (and the end clock if `last`), then stops it.
  auto run_ingest = [&](std::size_t from, std::size_t to, bool last) {
    auto ingest_ctx = testing::loopback_context(kDomain + 1, "test-ingest");
    ASSERT_TRUE(ingest_ctx);
    auto sut = services::IngestService::create(*ingest_ctx, ingest_config(state));
    ASSERT_TRUE(sut.ok()) << sut.error().message;
    testing::Background ingest_thread(**sut);
    ASSERT_TRUE(matched(**sut));
    for (std::size_t i = from; i < to; ++i) ASSERT_TRUE(robot_->write(to_msg(reports[i])).ok());
    ASSERT_TRUE(robot_->wait_for_acknowledgments(std::chrono::seconds(30)));
    if (last) {
      msg::RobotClock now;
      now.stamp_s(end_s);
      ASSERT_TRUE(clock_->write(now).ok());
      ASSERT_TRUE(clock_->wait_for_acknowledgments(std::chrono::seconds(30)));
    }
    // Everything sent was taken in (logged) before the stop; a restarted ingest gets the
    // robot's earlier reports again from the topic's history, and leaves them out.
    ASSERT_TRUE(wait_until([&] { return (*sut)->n_received() == to + (last ? 1 : 0); }));
    ingest_thread.stop();
    ASSERT_TRUE(ingest_thread.ok());
  };
  run_ingest(0, cut, false);
  run_ingest(cut, reports.size(), true);

  // Three days at two per session, and Thursday's begun: one closed session and one open.
  ASSERT_TRUE(
      wait_until([&] { return samples_->size() >= expected.size() && n_session_ends() == 1; }));
  EXPECT_EQ(recorder.sessions().size(), 2U);
  EXPECT_EQ(recorder.sessions()[1].days.size(), 2U);
  expect_samples(samples_->items(), expected,
                 static_cast<std::size_t>(expected_.vocabulary.size()));
}

TEST_F(LiveIngestTest, AClockTickWaitsForTheObservationsItNamesButNotForLostOnes) {
  open_robot_and_graph(kClockDomain);
  if (HasFatalFailure()) return;
  auto ingest_ctx = testing::loopback_context(kClockDomain, "test-ingest");
  ASSERT_TRUE(ingest_ctx);
  auto sut = services::IngestService::create(*ingest_ctx, ingest_config(""));
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  testing::Background ingest_thread(**sut);
  ASSERT_TRUE(matched(**sut));

  // Two days' reports with the robot's seqs 1..n: the first, then ticks every 12 hours up to
  // Wednesday 06:00 that name the last report, then the others. Taken first, the ticks would
  // make every report hours late; measured from the first report alone, they would leap more
  // than --max-time-step (a day) and be refused.
  const std::vector<scene::RobotReport> reports = reports_of(logs_, 2);
  const double wednesday_s = kMonday + 2 * kDay + 6 * 3600.0;
  scene::LiveRecorder recorder;
  const auto expected = offline_samples(reports, wednesday_s, recorder);
  ASSERT_TRUE(robot_->write(to_msg(reports[0], 1)).ok());
  ASSERT_TRUE(robot_->wait_for_acknowledgments(std::chrono::seconds(30)));
  msg::RobotClock tick;
  tick.last_seq(reports.size());
  for (double stamp_s = kMonday + 18 * 3600.0; stamp_s <= wednesday_s; stamp_s += kDay / 2) {
    tick.stamp_s(stamp_s);
    ASSERT_TRUE(clock_->write(tick).ok());
  }
  ASSERT_TRUE(clock_->wait_for_acknowledgments(std::chrono::seconds(30)));
  for (std::size_t i = 1; i < reports.size(); ++i) {
    ASSERT_TRUE(robot_->write(to_msg(reports[i], i + 1)).ok());
  }
  ASSERT_TRUE(wait_until([&] { return n_session_ends() == 1; }));
  expect_samples(samples_->items(), expected,
                 static_cast<std::size_t>(expected_.vocabulary.size()));
  EXPECT_EQ(rejects_->size(), 0U);

  // Ticks naming three observations that never come (lost while ingest was down, say) are held
  // for a while, then taken without them: Wednesday and Thursday close the next session.
  tick.last_seq(reports.size() + 3);
  for (const double stamp_s : {kMonday + 3 * kDay + 6 * 3600.0, kMonday + 4 * kDay + 6 * 3600.0}) {
    tick.stamp_s(stamp_s);
    ASSERT_TRUE(clock_->write(tick).ok());
  }
  ASSERT_TRUE(wait_until([&] { return n_session_ends() == 2; }));
  EXPECT_EQ(rejects_->size(), 0U);
  ingest_thread.stop();
  EXPECT_TRUE(ingest_thread.ok());
}

TEST_F(LiveIngestTest, AFarFutureClockTickIsRefusedUnlessTheNextInputsConfirmTheLeap) {
  open_robot_and_graph(kJumpDomain);
  if (HasFatalFailure()) return;
  const std::string state = (state_.path() / "ingest-live.sqlite").string();
  auto ingest_ctx = testing::loopback_context(kJumpDomain, "test-ingest");
  ASSERT_TRUE(ingest_ctx);
  auto sut = services::IngestService::create(*ingest_ctx, ingest_config(state));
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  testing::Background ingest_thread(**sut);
  ASSERT_TRUE(matched(**sut));

  // Two days' reports with a tick a year ahead in the middle of the first: taken, it would close
  // a year of days and make every later report late. Alone, it is refused and never logged.
  const std::vector<scene::RobotReport> reports = reports_of(logs_, 2);
  const std::size_t middle = logs_[0].observations.size() / 2;
  const double wednesday_s = kMonday + 2 * kDay + 6 * 3600.0;
  scene::LiveRecorder recorder;
  const auto expected = offline_samples(reports, wednesday_s, recorder);
  msg::RobotClock tick;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    ASSERT_TRUE(robot_->write(to_msg(reports[i])).ok());
    if (i == middle) {
      ASSERT_TRUE(robot_->wait_for_acknowledgments(std::chrono::seconds(30)));
      tick.stamp_s(kMonday + 365 * kDay);
      ASSERT_TRUE(clock_->write(tick).ok());
      ASSERT_TRUE(clock_->wait_for_acknowledgments(std::chrono::seconds(30)));
    }
  }
  ASSERT_TRUE(robot_->wait_for_acknowledgments(std::chrono::seconds(30)));
  tick.stamp_s(wednesday_s);
  ASSERT_TRUE(clock_->write(tick).ok());
  ASSERT_TRUE(wait_until([&] { return n_session_ends() == 1; }));
  expect_samples(samples_->items(), expected,
                 static_cast<std::size_t>(expected_.vocabulary.size()));
  ASSERT_TRUE(wait_until([&] { return rejects_->size() == 1; }));
  EXPECT_THAT(rejects_->items()[0].reason(), ::testing::HasSubstr("not confirmed"));
  EXPECT_THAT(rejects_->items()[0].reason(), ::testing::HasSubstr("not logged"));

  // A robot that was off for two days: its ticks from Friday on confirm the leap (the third is
  // the confirmation), and Wednesday and Thursday close the next session.
  for (int k = 0; k < 3; ++k) {
    tick.stamp_s(kMonday + 4 * kDay + 6 * 3600.0 + 600.0 * k);
    ASSERT_TRUE(clock_->write(tick).ok());
  }
  ASSERT_TRUE(wait_until([&] { return n_session_ends() == 2; }));
  EXPECT_EQ(rejects_->size(), 1U);
  ingest_thread.stop();
  ASSERT_TRUE(ingest_thread.ok());

  // The refused tick is not in the log: a restarted ingest replays the same days and no year.
  auto log = services::RobotInputLog::open(state);
  ASSERT_TRUE(log.ok()) << log.error().message;
  double newest_clock_s = 0.0;
  ASSERT_TRUE((*log)
                  ->replay([](const scene::RobotReport&) { return ok_status(); },
                           [&](double stamp_s) {
                             newest_clock_s = std::max(newest_clock_s, stamp_s);
                             return ok_status();
                           })
                  .ok());
  EXPECT_LT(newest_clock_s, kMonday + 5 * kDay);
}

}  // namespace
}  // namespace streak
