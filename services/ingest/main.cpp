// SPDX-License-Identifier: Apache-2.0
// streak-ingest: streams a dataset (or relays live observations) onto the pipeline's topics.
#include "ingest_service.hpp"
#include "streak/dds/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Validates observations and publishes them with session/day events.",
               "streak-ingest"};
  streak::dds::CommonOptions common;
  streak::services::IngestConfig config;
  std::string form = "auto";
  streak::dds::add_common_options(app, common, "ingest");
  app.add_option("--data", config.data_dir, "dataset directory (compact or raw form)")->required();
  app.add_option("--form", form, "auto, compact or raw")->capture_default_str();
  app.add_flag("--live", config.live,
               "live mode: days and learning sessions from a robot's streak/observations/raw "
               "and streak/clock instead of a dataset's days");
  std::string day_start = "05:00";
  app.add_option("--day-start", day_start, "live: local time the robot's days begin, HH:MM")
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
  app.add_option("--households", config.households, "households in session order (default all)");
  app.add_flag("!--no-test", config.include_test, "stream the training days only");
  app.add_option("--realtime", config.realtime_factor, "0 full speed, F = F x real time")
      ->capture_default_str();
  app.add_flag("--await-model", config.await_model,
               "wait for the model trained on a household before streaming its test days (live: "
               "hold the stream at each session's end until its model is out)");
  streak::dds::add_reader_wait_options(app, config.readers, "readers",
                                       "observation readers to wait for before publishing");
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto parsed = streak::scene::parse_form(form);
    if (!parsed) return parsed.error();
    config.form = *parsed;
    auto start = streak::scene::parse_clock_time(day_start);
    if (!start) return start.error();
    config.live_options.day_start_min = *start;
    if (config.live && config.state_path.empty()) {
      return streak::make_error(streak::ErrorCode::kConfig,
                                "--live needs --state FILE: the robot's input log, so that a "
                                "restart neither loses nor repeats what the robot sent");
    }
    return streak::dds::run_service<streak::services::IngestService>(common, config);
  });
}
