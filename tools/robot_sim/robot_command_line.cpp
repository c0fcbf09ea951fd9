// SPDX-License-Identifier: Apache-2.0
// streak-robot-sim's options (see robot_command_line.hpp).
#include "robot_command_line.hpp"

namespace streak::robot_sim {

void add_robot_options(CLI::App& app, RobotCommandLine& line) {
  dds::add_common_options(app, line.common, "robot-sim", "robot");
  app.add_option("--data", line.config.data_dir, "dataset directory (compact or raw form)")
      ->required();
  app.add_option("--form", line.form, "auto, compact or raw")->capture_default_str();
  app.add_option("--households", line.config.households, "households in play order (default all)")
      ->delimiter(',');
  app.add_option("--days", line.days, "train, test or all (training days, then test days)")
      ->capture_default_str();
  app.add_option("--max-days", line.config.max_days, "days per household (0: all)")
      ->capture_default_str();
  app.add_option("--start", line.config.start_date, "YYYY-MM-DD: the first day's local midnight")
      ->capture_default_str();
  app.add_option("--utc-offset", line.config.utc_offset_min, "minutes: local time = UTC + offset")
      ->capture_default_str();
  app.add_option("--clock-period", line.config.clock_period_s, "robot seconds between clock ticks")
      ->capture_default_str();
  app.add_option("--realtime", line.config.factor,
                 "pace: F x real time (0: as fast as the readers take it)")
      ->capture_default_str();
  dds::add_reader_wait_options(app, line.config.readers, "readers",
                               "readers of observations and clock to wait for");
}

Result<RobotSimConfig> robot_config(const RobotCommandLine& line) {
  RobotSimConfig config = line.config;
  auto form = scene::parse_form(line.form);
  if (!form) return form.error();
  config.form = *form;
  auto days = parse_day_selection(line.days);
  if (!days) return days.error();
  config.days = *days;
  return config;
}

}  // namespace streak::robot_sim
