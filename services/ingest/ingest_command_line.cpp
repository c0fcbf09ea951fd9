// SPDX-License-Identifier: Apache-2.0
// streak-ingest's options (see ingest_command_line.hpp).
#include "ingest_command_line.hpp"

#include "streak/scene/live_clock.hpp"

namespace streak::services {

void add_ingest_options(CLI::App& app, IngestCommandLine& line) {
  IngestConfig& config = line.config;
  dds::add_common_options(app, line.common, "ingest");
  app.add_option("--data", config.data_dir, "dataset directory (compact or raw form)")->required();
  app.add_option("--form", line.form, "auto, compact or raw")->capture_default_str();
  app.add_flag("--live", config.live,
               "live mode: days and learning sessions from a robot's streak/observations/raw "
               "and streak/clock instead of a dataset's days");
  line.day_start = scene::clock_time_text(config.live_options.day_start_min);
  app.add_option("--day-start", line.day_start, "live: local time the robot's days begin, HH:MM")
      ->capture_default_str();
  app.add_option("--utc-offset", config.live_options.utc_offset_min,
                 "live: local time minus UTC, minutes")
      ->capture_default_str();
  app.add_option("--reorder", config.live_options.reorder_s,
                 "live: seconds an observation may come late and still be put in order")
      ->capture_default_str();
  app.add_option("--max-time-step", config.live_options.max_time_step_s,
                 "live: seconds robot time may leap forward at once; a larger leap is taken only "
                 "after 3 inputs in a row confirm it, else refused")
      ->capture_default_str();
  app.add_option("--days-per-session", config.live_options.days_per_session,
                 "live: days of a household per learning session (another household also closes "
                 "one)")
      ->capture_default_str();
  app.add_option("--state", config.state_path,
                 "live (required): the robot's input log (SQLite), replayed after a restart; "
                 "':memory:' keeps it in memory, so a restart forgets the days so far and takes "
                 "the robot's recent history as new");
  app.add_option("--households", config.households, "households in session order (default all)")
      ->delimiter(',');
  app.add_flag("!--no-test", config.include_test, "stream the training days only");
  app.add_option("--realtime", config.realtime_factor, "pace: F x real time (0: full speed)")
      ->capture_default_str();
  app.add_option("--await-timeout", config.await_timeout_s,
                 "seconds to hold the stream for an awaited model before streaming on")
      ->capture_default_str();
  app.add_flag("--await-model", config.await_model,
               "wait for the model trained on a household before streaming its test days (live: "
               "hold the stream at each session's end until its model is out)");
  dds::add_reader_wait_options(app, config.readers, "readers",
                               "observation readers to wait for before publishing");
}

Result<IngestConfig> ingest_config(const IngestCommandLine& line) {
  IngestConfig config = line.config;
  auto form = scene::parse_form(line.form);
  if (!form) return form.error();
  config.form = *form;
  auto start = scene::parse_clock_time(line.day_start);
  if (!start) return start.error();
  config.live_options.day_start_min = *start;
  if (config.live && config.state_path.empty()) {
    return make_error(ErrorCode::kConfig,
                      "--live needs --state FILE: the robot's input log, so that a restart "
                      "neither loses nor repeats what the robot sent");
  }
  return config;
}

}  // namespace streak::services
