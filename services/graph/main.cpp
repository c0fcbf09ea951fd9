// SPDX-License-Identifier: Apache-2.0
// streak-graph: observations -> graph states, deltas and training samples per dt tick.
#include "graph_service.hpp"
#include "streak/dds/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Builds graph states, deltas and samples on the dt grid.", "streak-graph"};
  streak::dds::CommonOptions common;
  streak::services::GraphConfig config;
  std::string form = "auto";
  streak::dds::add_common_options(app, common, "graph");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary, household nodes)")
      ->required();
  app.add_option("--form", form, "auto, compact or raw")->capture_default_str();
  app.add_option("--dt", config.dt_min, "grid step in minutes")->capture_default_str();
  app.add_option("--exit-after-sessions", config.exit_after_sessions,
                 "exit after this many sessions ended (0: run until SIGINT/SIGTERM)")
      ->capture_default_str();
  app.add_option("--state", config.state_path,
                 "checkpoint file: a restart continues the stream there (none: starts over)");
  app.add_option("--sample-window", config.sample_window,
                 "publish no sample this many seqs beyond what streak-buffer committed (0: no "
                 "limit, for a run without a buffer)")
      ->capture_default_str();
  app.add_option("--state-window", config.state_window,
                 "publish no graph state this many seqs beyond what streak-predict answered (0: "
                 "no limit, for a run without a predictor)")
      ->capture_default_str();
  streak::dds::add_reader_wait_options(app, config.state_readers, "state-readers",
                                       "take no observation before this many graph-state readers "
                                       "matched (e.g. 1 for streak-predict): none misses a tick");
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto parsed = streak::scene::parse_form(form);
    if (!parsed) return parsed.error();
    config.form = *parsed;
    return streak::dds::run_service<streak::services::GraphService>(common, config);
  });
}
