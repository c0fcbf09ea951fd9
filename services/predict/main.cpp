// SPDX-License-Identifier: Apache-2.0
// streak-predict: the newest model + every graph state tick -> which objects move, where, when.
#include "predict_service.hpp"
#include "streak/dds/service_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Predicts object relocations for every graph state and request.", "streak-predict"};
  streak::dds::CommonOptions common;
  streak::services::PredictConfig config;
  streak::dds::add_common_options(app, common, "predict");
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
  app.add_option("--threshold", config.rule.threshold,
                 "a move counts only if its probability exceeds this")
      ->capture_default_str();
  app.add_option("--move-ratio", config.rule.move_ratio,
                 "a node moves when its most probable other parent has at least this times the "
                 "probability of its current one (1: the paper's argmax rule; < 1: more moves)")
      ->capture_default_str();
  app.add_flag("--await-model", config.await_model,
               "hold each session's test-day states until that session's model is in use "
               "(fail after an hour without it), and adopt a model only once the states reach "
               "the session after those it learned from");
  streak::dds::add_reader_wait_options(app, config.prediction_readers, "prediction-readers",
                                       "take no graph state before this many prediction readers "
                                       "matched: none misses a prediction");
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    return streak::dds::run_service<streak::services::PredictService>(common, config);
  });
}
