// SPDX-License-Identifier: Apache-2.0
// RobotSimulator: plays households of a dataset onto streak/observations/raw as a robot would,
// with its clock on streak/clock (RobotScript decides what and when; this class paces and
// writes). Households play one after another on consecutive calendar days, each with its chosen
// days; it starts once its readers are matched, logs every day and ends with a summary.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "played_days.hpp"
#include "robot_script.hpp"
#include "streak/dds/await_readers.hpp"
#include "streak/dds/writer.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::robot_sim {

struct RobotSimConfig {
  std::string data_dir;  // a dataset in either form (HOMER, or streak-dataset synth output)
  scene::DatasetForm form = scene::DatasetForm::kAuto;
  std::vector<std::string> households;  // played in this order; empty: all, in dataset order
  DaySelection days = DaySelection::kAll;
  std::int32_t max_days = 0;              // per household; 0: every selected day
  std::string start_date = "2027-01-04";  // local midnight of the first played day
  std::int32_t utc_offset_min = 0;        // local time = UTC + offset
  double clock_period_s = 60.0;           // robot seconds between clock ticks
  double factor = 0.0;                    // F x real time; 0: as fast as the readers take it
  // Readers of the raw observations and of the clock to wait for (streak-ingest --live).
  dds::ReaderWait readers{1, 60.0};
};

// What a run published (up to a stop request, which may end it within a day).
struct RobotSimSummary {
  std::int32_t n_households = 0;  // begun
  std::int32_t n_days = 0;        // published whole
  std::int64_t n_observations = 0;
  std::int64_t n_clock_ticks = 0;
  double first_stamp_s = 0.0;  // of the first and the last sample written
  double last_stamp_s = 0.0;
  bool stopped = false;
};

class RobotSimulator {
 public:
  // Opens the dataset and checks the config: kConfig for a negative factor or max_days, a clock
  // period that is not positive, a bad date or offset, a household the dataset lacks.
  static Result<std::unique_ptr<RobotSimulator>> create(dds::ServiceContext& ctx,
                                                        const RobotSimConfig& config);

  // Waits for the readers, plays every household and returns; early (ok) on stop. Errors: the
  // readers did not come, a day is invalid or overlaps the next on the clock, a write timed out.
  Status run(const std::atomic<bool>& stop);

  const RobotSimSummary& summary() const { return summary_; }

 private:
  RobotSimulator(const RobotSimConfig& config, scene::DatasetSource source, RobotCalendar calendar);
  Status play_household(const std::string& household, RobotScript& script,
                        const std::atomic<bool>& stop);
  // Writes the events in order, each once its stamp is due at the pacing factor.
  Status publish(const std::vector<RobotEvent>& events, const std::atomic<bool>& stop);
  void wait_until_due(double stamp_s, const std::atomic<bool>& stop);
  void log_summary() const;

  RobotSimConfig config_;
  scene::DatasetSource source_;
  RobotCalendar calendar_;
  std::unique_ptr<dds::Writer<msg::RobotObservationPubSubType>> observations_;
  std::unique_ptr<dds::Writer<msg::RobotClockPubSubType>> clock_;
  RobotSimSummary summary_;
  bool paced_ = false;  // the first event fixed the pacing origin
  double pace_origin_stamp_s_ = 0.0;
  double pace_origin_wall_s_ = 0.0;
};

}  // namespace streak::robot_sim
