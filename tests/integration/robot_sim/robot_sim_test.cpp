// SPDX-License-Identifier: Apache-2.0
// streak-robot-sim's RobotSimulator over loopback DDS in one process (domains 178 and 179): a
// reader receives every observation of a multi-household synthetic run in order and every clock
// tick, exactly what RobotScript plays from the dataset; without readers it fails naming the
// topic, and a household the dataset lacks is a config error.
#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "robot_run.hpp"
#include "robot_simulator.hpp"
#include "streak/scene/synthetic.hpp"

namespace streak::robot_sim {
namespace {

class RobotSimulatorTest : public ::testing::Test {
 protected:
  // A config playing a synthetic dataset of n households with 2 training days and 1 test day.
  RobotSimConfig config_of(std::int32_t n_households) {
    scene::SyntheticConfig synthetic;
    synthetic.n_households = n_households;
    synthetic.n_train_days = 2;
    synthetic.n_test_days = 1;
    EXPECT_TRUE(scene::write_synthetic_dataset(dir_.path(), synthetic).ok());
    RobotSimConfig config;
    config.data_dir = dir_.path().string();
    return config;
  }

  testing::TempDir dir_;
};

TEST_F(RobotSimulatorTest, ReaderReceivesEveryObservationInOrderAndEveryClockTick) {
  RobotSimConfig config = config_of(3);
  auto robot_ctx = testing::loopback_context(178, "test-robot");
  auto reader_ctx = testing::loopback_context(178, "test-reader");
  ASSERT_TRUE(robot_ctx && reader_ctx);
  testing::Collector<msg::RobotObservationPubSubType> observations(*reader_ctx,
                                                                   dds::topics::kRawObservations);
  testing::Collector<msg::RobotClockPubSubType> clock(*reader_ctx, dds::topics::kClock);
  config.households = {"household1", "household0", "household2"};
  config.factor = 0.0;
  config.readers = {1, 30.0};
  auto sut = RobotSimulator::create(*robot_ctx, config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  // Volatile topics: the reader's side must have matched too, or in-process delivery drops.
  ASSERT_TRUE(
      testing::wait_until([&] { return observations.matched() > 0 && clock.matched() > 0; }));

  const std::atomic<bool> stop{false};
  const Status ran = (*sut)->run(stop);
  ASSERT_TRUE(ran.ok()) << ran.error().message;

  const testing::RobotRun expected =
      testing::play_robot_run(dir_.path(), config.households, DaySelection::kAll, 0,
                              *RobotCalendar::create(config.start_date, 0), config.clock_period_s);
  std::vector<msg::RobotObservation> expected_observations;
  std::vector<double> expected_ticks;
  std::vector<std::uint64_t> expected_last_seqs;  // of each tick: the observations before it
  for (const RobotEvent& event : expected.events()) {
    if (event.observation) {
      expected_observations.push_back(*event.observation);
      expected_observations.back().seq(expected_observations.size());  // the robot's count
    } else {
      expected_last_seqs.push_back(expected_observations.size());
      expected_ticks.push_back(event.stamp_s);
    }
  }
  ASSERT_TRUE(testing::wait_until([&] {
    return observations.size() >= expected_observations.size() &&
           clock.size() >= expected_ticks.size();
  }));
  const auto received = observations.items();
  ASSERT_EQ(received.size(), expected_observations.size());
  for (std::size_t i = 0; i < received.size(); ++i) {
    ASSERT_TRUE(received[i] == expected_observations[i])
        << "observation " << i << ": " << received[i].household() << " object "
        << received[i].object_id() << " at " << received[i].stamp_s() << ", expected "
        << expected_observations[i].household() << " object "
        << expected_observations[i].object_id() << " at " << expected_observations[i].stamp_s();
  }
  const auto ticks = clock.items();
  ASSERT_EQ(ticks.size(), expected_ticks.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ASSERT_EQ(ticks[i].stamp_s(), expected_ticks[i]) << "clock tick " << i;
    ASSERT_EQ(ticks[i].last_seq(), expected_last_seqs[i]) << "clock tick " << i;
  }
  const RobotSimSummary& summary = (*sut)->summary();
  EXPECT_EQ(summary.n_households, 3);
  EXPECT_EQ(summary.n_days, 9);
  EXPECT_EQ(summary.n_observations, static_cast<std::int64_t>(expected_observations.size()));
  EXPECT_EQ(summary.n_clock_ticks, static_cast<std::int64_t>(expected_ticks.size()));
  EXPECT_EQ(summary.first_stamp_s, expected_ticks.front());
  EXPECT_EQ(summary.last_stamp_s, expected_ticks.back());
  EXPECT_FALSE(summary.stopped);
}

TEST_F(RobotSimulatorTest, WithoutReadersItFailsNamingTheTopic) {
  RobotSimConfig config = config_of(1);
  auto robot_ctx = testing::loopback_context(179, "test-robot");
  ASSERT_TRUE(robot_ctx);
  config.readers = {1, 0.2};
  auto sut = RobotSimulator::create(*robot_ctx, config);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  const std::atomic<bool> stop{false};
  const Status ran = (*sut)->run(stop);
  ASSERT_FALSE(ran.ok());
  EXPECT_EQ(ran.error().code, ErrorCode::kDds);
  EXPECT_NE(ran.error().message.find("streak/observations/raw"), std::string::npos)
      << ran.error().message;
  EXPECT_EQ((*sut)->summary().n_days, 0);
}

TEST_F(RobotSimulatorTest, UnknownHouseholdOrBadFlagIsAConfigError) {
  RobotSimConfig config = config_of(1);
  auto robot_ctx = testing::loopback_context(179, "test-robot");
  ASSERT_TRUE(robot_ctx);
  config.households = {"household7"};
  auto unknown = RobotSimulator::create(*robot_ctx, config);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kConfig);
  EXPECT_NE(unknown.error().message.find("household7"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("household0"), std::string::npos);
  config.households.clear();
  config.clock_period_s = 0.0;
  EXPECT_FALSE(RobotSimulator::create(*robot_ctx, config).ok());
  config.clock_period_s = 60.0;
  config.factor = -1.0;
  EXPECT_FALSE(RobotSimulator::create(*robot_ctx, config).ok());
}

}  // namespace
}  // namespace streak::robot_sim
