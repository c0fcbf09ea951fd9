// SPDX-License-Identifier: Apache-2.0
// The services' command lines (see service_args.hpp).
#include "service_args.hpp"

namespace streak::launch {

std::vector<ServiceCommand> service_commands(const PipelineSettings& s) {
  const std::string seed = std::to_string(s.seed);
  std::vector<std::string> buffer{"--data",     s.data_dir, "--db",   s.db_path,
                                  "--strategy", s.strategy, "--seed", seed};
  std::vector<std::string> train{
      "--data",   s.data_dir, "--checkpoints",          s.checkpoint_dir, "--strategy",
      s.strategy, "--epochs", std::to_string(s.epochs), "--seed",         seed};
  for (const std::string& arg : learn::strategy_option_args(s.learning)) {
    buffer.push_back(arg);
    train.push_back(arg);
  }
  // The graph service holds its stream until the predictor and the launcher's watcher matched,
  // and the predictor until the watcher did, so the start does not depend on the recent history
  // those topics keep for readers that join late (a restarted service's).
  std::vector<std::string> predict{"--data",
                                   s.data_dir,
                                   "--await-model",
                                   "--state",
                                   s.predict_state,
                                   "--scores",
                                   s.predict_scores,
                                   "--wait-prediction-readers",
                                   "1"};
  std::vector<std::string> graph{"--data",
                                 s.data_dir,
                                 "--state",
                                 s.graph_state,
                                 "--exit-after-sessions",
                                 std::to_string(s.households.size()),
                                 "--wait-state-readers",
                                 "2"};
  std::vector<std::string> ingest{"--data", s.data_dir, "--await-model", "--realtime",
                                  learn::exact_flag_value(s.realtime)};
  for (const std::string& household : s.households) {
    ingest.push_back("--households");
    ingest.push_back(household);
  }
  return {{"buffer", std::move(buffer)},
          {"train", std::move(train)},
          {"predict", std::move(predict)},
          {"graph", std::move(graph)},
          {"ingest", std::move(ingest)}};
}

}  // namespace streak::launch
