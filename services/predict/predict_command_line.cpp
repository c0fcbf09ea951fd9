// SPDX-License-Identifier: Apache-2.0
// streak-predict's options (see predict_command_line.hpp).
#include "predict_command_line.hpp"

#include "streak/eval/decision_rule_options.hpp"

namespace streak::services {

void add_predict_options(CLI::App& app, PredictCommandLine& line) {
  PredictConfig& config = line.config;
  dds::add_common_options(app, line.common, "predict");
  app.add_option("--data", config.data_dir, "dataset directory (the node vocabulary)")->required();
  app.add_option("--steps", config.n_steps, "rollout steps of dt per tick prediction (1..12)")
      ->capture_default_str();
  app.add_option("--dt", config.dt_min, "grid step in minutes")->capture_default_str();
  app.add_option("--state", config.state_path,
                 "file keeping the seq of the last graph state answered (one stream for all "
                 "households): a restart answers what it missed, nothing twice (none: not kept)");
  app.add_option("--scores", config.scores_path,
                 "SQLite file of the online scores per day and model version, with the open "
                 "day's pending predictions: a restart continues the day (none: published only)");
  eval::add_decision_rule_options(app, config.rule);
  app.add_flag("--await-model", config.await_model,
               "hold each session's test-day states until that session's model is in use "
               "(fail after an hour without it), and adopt a model only once the states reach "
               "the session after those it learned from");
  dds::add_reader_wait_options(app, config.prediction_readers, "prediction-readers",
                               "take no graph state before this many prediction readers "
                               "matched: none misses a prediction");
}

Result<PredictConfig> predict_config(const PredictCommandLine& line) { return line.config; }

}  // namespace streak::services
