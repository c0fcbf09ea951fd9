// SPDX-License-Identifier: Apache-2.0
// streak-robot-sim: plays dataset households onto streak/observations/raw and streak/clock as a
// robot would (see robot_simulator.hpp).
#include "robot_simulator.hpp"
#include "streak/dds/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Plays households of a dataset as a robot's observations (only what changed, "
      "stamped by a robot clock) onto streak/observations/raw, ticking streak/clock.",
      "streak-robot-sim"};
  streak::dds::CommonOptions common;
  streak::robot_sim::RobotSimConfig config;
  std::string form = "auto";
  std::string days = "all";
  streak::dds::add_common_options(app, common, "robot-sim", "robot");
  app.add_option("--data", config.data_dir, "dataset directory (compact or raw form)")->required();
  app.add_option("--form", form, "auto, compact or raw")->capture_default_str();
  app.add_option("--households", config.households, "households in play order (default all)")
      ->delimiter(',');
  app.add_option("--days", days, "train, test or all (training days, then test days)")
      ->capture_default_str();
  app.add_option("--max-days", config.max_days, "days per household (0: all)")
      ->capture_default_str();
  app.add_option("--start", config.start_date, "YYYY-MM-DD: the first day's local midnight")
      ->capture_default_str();
  app.add_option("--utc-offset", config.utc_offset_min, "minutes: local time = UTC + offset")
      ->capture_default_str();
  app.add_option("--clock-period", config.clock_period_s, "robot seconds between clock ticks")
      ->capture_default_str();
  app.add_option("--factor", config.factor, "F x real time (0: as fast as the readers take it)")
      ->capture_default_str();
  app.add_option("--readers", config.readers.n_readers,
                 "readers of observations and clock to wait for")
      ->capture_default_str();
  app.add_option("--wait-timeout", config.readers.timeout_s, "seconds to wait for those readers")
      ->capture_default_str();
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto parsed_form = streak::scene::parse_form(form);
    if (!parsed_form) return parsed_form.error();
    config.form = *parsed_form;
    auto parsed_days = streak::robot_sim::parse_day_selection(days);
    if (!parsed_days) return parsed_days.error();
    config.days = *parsed_days;
    return streak::dds::run_service<streak::robot_sim::RobotSimulator>(common, config);
  });
}
