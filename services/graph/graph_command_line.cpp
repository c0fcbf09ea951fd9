// SPDX-License-Identifier: Apache-2.0
// streak-graph's options (see graph_command_line.hpp).
#include "graph_command_line.hpp"

namespace streak::services {

void add_graph_options(CLI::App& app, GraphCommandLine& line) {
  GraphConfig& config = line.config;
  dds::add_common_options(app, line.common, "graph");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary, household nodes)")
      ->required();
  app.add_option("--form", line.form, "auto, compact or raw")->capture_default_str();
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
  dds::add_reader_wait_options(app, config.state_readers, "state-readers",
                               "take no observation before this many graph-state readers "
                               "matched (e.g. 1 for streak-predict): none misses a tick");
}

Result<GraphConfig> graph_config(const GraphCommandLine& line) {
  GraphConfig config = line.config;
  auto form = scene::parse_form(line.form);
  if (!form) return form.error();
  config.form = *form;
  return config;
}

}  // namespace streak::services
