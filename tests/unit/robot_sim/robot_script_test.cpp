// SPDX-License-Identifier: Apache-2.0
// RobotScript on a synthetic dataset, checked against the dataset's rows: the observations
// replayed into a belief give the dataset's state at every row time (nothing lost, nothing
// extra, nothing repeated), the first day of a household is a full survey and later days report
// only what changed, stamps follow the calendar and never go back, the clock ticks at least every
// period and right before each observation, and households follow each other in the given order.
// The same replay on HOMER when ../shared/homer is there.
#include "robot_script.hpp"

#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "robot_run.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/synthetic.hpp"

namespace streak::robot_sim {
namespace {

constexpr double kJan4th2027Utc = 1799020800.0;  // the default --start, 00:00 UTC
constexpr double kClockPeriodS = 60.0;

// object id -> (relation, location id): where the dataset has, or the robot saw, every object.
using Placement = std::map<std::int32_t, std::pair<msg::Relation, std::int32_t>>;

std::pair<msg::Relation, std::int32_t> place_of(const scene::Observation& row) {
  return {dds::to_msg(row.relation), row.location_id};
}
std::pair<msg::Relation, std::int32_t> place_of(const msg::RobotObservation& observation) {
  return {observation.relation(), observation.location_id()};
}

std::vector<msg::RobotObservation> observations_of(const std::vector<RobotEvent>& events) {
  std::vector<msg::RobotObservation> observations;
  for (const RobotEvent& event : events) {
    if (event.observation) observations.push_back(*event.observation);
  }
  return observations;
}

std::string label_of(const testing::RobotRun& run, std::size_t day) {
  return fmt::format("{} {} day {}", run.households[day], scene::split_name(run.logs[day].split),
                     run.logs[day].index);
}

bool starts_household(const testing::RobotRun& run, std::size_t day) {
  return day == 0 || run.households[day] != run.households[day - 1];
}

class RobotScriptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene::SyntheticConfig config;
    config.n_households = 3;
    config.n_train_days = 4;
    config.n_test_days = 2;
    ASSERT_TRUE(scene::write_synthetic_dataset(dir_.path(), config).ok());
  }

  testing::RobotRun play(const std::vector<std::string>& households,
                         DaySelection selection = DaySelection::kAll, std::int32_t max_days = 0) {
    return testing::play_robot_run(dir_.path(), households, selection, max_days, calendar_,
                                   kClockPeriodS);
  }

  testing::TempDir dir_;
  RobotCalendar calendar_ = *RobotCalendar::create("2027-01-04", 0);
  const std::vector<std::string> all_ = {"household0", "household1", "household2"};
};

// At every row time of every day, the belief built from the observations so far equals the
// dataset's state; no observation repeats what the robot believes already.
void expect_replay_gives_every_state(const testing::RobotRun& run, const RobotCalendar& calendar) {
  Placement belief;
  for (std::size_t day = 0; day < run.days.size(); ++day) {
    SCOPED_TRACE(label_of(run, day));
    if (starts_household(run, day)) belief.clear();
    const std::vector<scene::Observation>& rows = run.logs[day].observations;
    const std::vector<msg::RobotObservation> observations = observations_of(run.days[day].events);
    Placement truth;
    std::size_t next = 0;
    for (std::size_t row = 0; row < rows.size();) {
      const double time_min = rows[row].time_min;
      for (; row < rows.size() && rows[row].time_min == time_min; ++row) {
        truth[rows[row].object_id] = place_of(rows[row]);
      }
      const double stamp_s = calendar.stamp_s(run.days[day].calendar_day, time_min);
      for (; next < observations.size() && observations[next].stamp_s() <= stamp_s; ++next) {
        const auto believed = belief.find(observations[next].object_id());
        if (believed != belief.end()) {
          EXPECT_NE(believed->second, place_of(observations[next]))
              << "object " << observations[next].object_id() << " reported again unchanged";
        }
        belief[observations[next].object_id()] = place_of(observations[next]);
      }
      ASSERT_EQ(belief, truth) << "at minute " << time_min;
    }
    EXPECT_EQ(next, observations.size()) << "observations after the day's last row";
  }
}

TEST_F(RobotScriptTest, ReplayedObservationsGiveTheDatasetStateAtEveryRowTime) {
  const testing::RobotRun run = play(all_);
  ASSERT_EQ(run.days.size(), 18u);
  expect_replay_gives_every_state(run, calendar_);
}

TEST_F(RobotScriptTest, FirstDayIsAFullSurveyAndLaterDaysReportOnlyChanges) {
  const testing::RobotRun run = play(all_);
  auto source = scene::DatasetSource::open(dir_.path());
  ASSERT_TRUE(source.ok());
  Placement previous_end;  // the dataset's state at the end of the previous day
  std::size_t n_rows = 0;
  std::size_t n_observations = 0;
  for (std::size_t day = 0; day < run.days.size(); ++day) {
    SCOPED_TRACE(label_of(run, day));
    const scene::DayLog& log = run.logs[day];
    const RobotDay& played = run.days[day];
    const std::vector<msg::RobotObservation> observations = observations_of(played.events);
    std::int32_t n_changed_overnight = 0;
    std::int32_t n_changed_later = 0;
    Placement truth;
    for (const scene::Observation& row : log.observations) {
      const bool first_time = row.time_min == log.first_time_min;
      const Placement& before = first_time ? previous_end : truth;
      const auto known = before.find(row.object_id);
      if (known == before.end() || known->second != place_of(row)) {
        ++(first_time ? n_changed_overnight : n_changed_later);
      }
      truth[row.object_id] = place_of(row);
    }
    if (starts_household(run, day)) {
      auto nodes = source->household_nodes(run.households[day]);
      ASSERT_TRUE(nodes.ok());
      std::int32_t n_objects = 0;  // every node but the rooms has a place
      for (const scene::Node& node : nodes->nodes())
        n_objects += !scene::is_room_category(node.category);
      EXPECT_EQ(played.n_snapshot_reports, n_objects) << "a full survey";
      ASSERT_GE(observations.size(), static_cast<std::size_t>(n_objects));
      for (std::size_t survey = 0; survey < static_cast<std::size_t>(n_objects); ++survey) {
        EXPECT_EQ(observations[survey].stamp_s(), played.first_stamp_s);
      }
    } else {
      EXPECT_EQ(played.n_snapshot_reports, n_changed_overnight);
    }
    EXPECT_EQ(played.n_move_reports, n_changed_later);
    EXPECT_EQ(observations.size(), static_cast<std::size_t>(played.n_observations()));
    previous_end = truth;
    n_rows += log.observations.size();
    n_observations += static_cast<std::size_t>(played.n_observations());
  }
  // The synthetic days start from their household's home places again, so most first rows and
  // some later ones repeat what the robot saw: those are left out.
  EXPECT_LT(n_observations, n_rows);
}

TEST_F(RobotScriptTest, StampsFollowTheCalendarAndHouseholdsFollowEachOther) {
  const testing::RobotRun run = play({"household2", "household0"}, DaySelection::kAll, 3);
  ASSERT_EQ(run.days.size(), 6u);
  for (std::size_t day = 0; day < run.days.size(); ++day) {
    SCOPED_TRACE(label_of(run, day));
    const RobotDay& played = run.days[day];
    EXPECT_EQ(played.calendar_day, static_cast<std::int32_t>(day));
    EXPECT_EQ(played.household, day < 3 ? "household2" : "household0");
    const double midnight_s = kJan4th2027Utc + static_cast<double>(day) * 86400.0;
    EXPECT_EQ(played.first_stamp_s, midnight_s + run.logs[day].first_time_min * 60.0);
    EXPECT_EQ(played.end_stamp_s, midnight_s + run.logs[day].last_time_min * 60.0);
    for (const msg::RobotObservation& observation : observations_of(played.events)) {
      EXPECT_EQ(observation.household(), played.household);
      const auto& rows = run.logs[day].observations;
      const bool at_a_row_time = std::any_of(rows.begin(), rows.end(), [&](const auto& row) {
        return row.object_id == observation.object_id() &&
               observation.stamp_s() == midnight_s + row.time_min * 60.0;
      });
      EXPECT_TRUE(at_a_row_time) << "object " << observation.object_id() << " at "
                                 << observation.stamp_s();
    }
  }
  const std::vector<RobotEvent> events = run.events();
  std::optional<double> last_tick_s;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (i > 0) {
      ASSERT_LE(events[i - 1].stamp_s, events[i].stamp_s) << "event " << i;
    }
    if (events[i].observation) {
      ASSERT_TRUE(last_tick_s.has_value());
      EXPECT_EQ(*last_tick_s, events[i].stamp_s) << "no clock tick right before event " << i;
      continue;
    }
    if (last_tick_s) {
      EXPECT_LT(*last_tick_s, events[i].stamp_s) << "clock tick " << i << " repeated";
      EXPECT_LE(events[i].stamp_s - *last_tick_s, kClockPeriodS) << "clock gap before " << i;
    }
    last_tick_s = events[i].stamp_s;
  }
  // The clock runs on to where a seventh day would begin, past every day cut.
  ASSERT_FALSE(run.closing.empty());
  EXPECT_EQ(run.closing.back().stamp_s,
            kJan4th2027Utc + 6 * 86400.0 + run.logs.back().first_time_min * 60.0);
}

TEST_F(RobotScriptTest, DaySelectionAndMaxDaysChooseTheDaysPlayed) {
  const testing::RobotRun tests = play(all_, DaySelection::kTest, 1);
  ASSERT_EQ(tests.days.size(), 3u);
  for (const scene::DayLog& log : tests.logs) {
    EXPECT_EQ(log.split, scene::Split::kTest);
    EXPECT_EQ(log.index, 0);
  }
  const testing::RobotRun train = play({"household1"}, DaySelection::kTrain);
  ASSERT_EQ(train.days.size(), 4u);
  for (std::size_t day = 0; day < train.logs.size(); ++day) {
    EXPECT_EQ(train.logs[day].split, scene::Split::kTrain);
    EXPECT_EQ(train.logs[day].index, static_cast<std::int32_t>(day));
  }
  EXPECT_FALSE(parse_day_selection("validation").ok());
}

scene::DayLog one_row_day(std::int32_t index, double first_time_min, double last_time_min) {
  scene::DayLog log;
  log.index = index;
  log.first_time_min = first_time_min;
  log.last_time_min = last_time_min;
  log.source = fmt::format("train/{:03}.csv", index);
  log.observations = {{first_time_min, 10, scene::Relation::kOn, 2}};
  return log;
}

TEST_F(RobotScriptTest, UnchangedDayReportsOnlyTheClockAndANewHouseholdIsSurveyedAgain) {
  RobotScript sut(calendar_, kClockPeriodS);
  ASSERT_EQ(sut.play("household0", one_row_day(0, 360.0, 1200.0))->n_snapshot_reports, 1);
  const auto unchanged = sut.play("household0", one_row_day(1, 360.0, 1200.0));
  ASSERT_TRUE(unchanged.ok());
  EXPECT_EQ(unchanged->n_observations(), 0);
  EXPECT_TRUE(observations_of(unchanged->events).empty());
  EXPECT_GT(unchanged->n_clock_ticks, 0);
  EXPECT_EQ(sut.play("household1", one_row_day(0, 360.0, 1200.0))->n_snapshot_reports, 1);
}

TEST_F(RobotScriptTest, DayBeginningBeforeThePreviousEndedIsAnErrorNamingBoth) {
  RobotScript sut(calendar_, kClockPeriodS);
  ASSERT_TRUE(sut.play("household0", one_row_day(0, 360.0, 1900.0)).ok());  // ends 07:40 next day
  const auto overlapping = sut.play("household0", one_row_day(1, 420.0, 1300.0));
  ASSERT_FALSE(overlapping.ok());
  EXPECT_EQ(overlapping.error().code, ErrorCode::kValidation);
  for (const char* part : {"household0 train day 1", "train/001.csv", "household0 train day 0"}) {
    EXPECT_NE(overlapping.error().message.find(part), std::string::npos)
        << overlapping.error().message;
  }
}

TEST(RobotScriptHomerTest, ReplayedObservationsGiveEveryHomerStateAtEveryRowTime) {
  const std::filesystem::path homer = std::filesystem::path(STREAK_SHARED_DIR) / "homer";
  if (!std::filesystem::exists(homer / "union_nodes.csv")) GTEST_SKIP() << "no " << homer;
  const RobotCalendar calendar = *RobotCalendar::create("2027-01-04", 0);
  const testing::RobotRun run = testing::play_robot_run(
      homer, {"household0", "household1", "household2", "household3", "household4"},
      DaySelection::kAll, 0, calendar, kClockPeriodS);
  ASSERT_EQ(run.days.size(), 300u);  // no day overlaps the next on the clock either
  expect_replay_gives_every_state(run, calendar);
}

}  // namespace
}  // namespace streak::robot_sim
