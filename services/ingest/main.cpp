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
  app.add_flag("--live", config.live, "relay streak/observations/raw instead of reading days");
  app.add_option("--households", config.households, "households in session order (default all)");
  app.add_flag("!--no-test", config.include_test, "stream the training days only");
  app.add_option("--realtime", config.realtime_factor, "0 full speed, F = F x real time")
      ->capture_default_str();
  app.add_flag("--await-model", config.await_model,
               "wait for the model trained on a household before streaming its test days");
  streak::dds::add_reader_wait_options(app, config.readers, "readers",
                                       "observation readers to wait for before publishing");
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto parsed = streak::scene::parse_form(form);
    if (!parsed) return parsed.error();
    config.form = *parsed;
    return streak::dds::run_service<streak::services::IngestService>(common, config);
  });
}
