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
                                   "--state",
                                   s.predict_state,
                                   "--scores",
                                   s.predict_scores,
                                   "--wait-prediction-readers",
                                   "1"};
  std::vector<std::string> graph{
      "--data", s.data_dir, "--state", s.graph_state, "--wait-state-readers", "2"};
  std::vector<std::string> households;
  for (const std::string& household : s.households) {
    households.push_back("--households");
    households.push_back(household);
  }
  std::vector<ServiceCommand> commands{
      {"buffer", std::move(buffer)}, {"train", std::move(train)}, {"predict", predict}};
  if (!s.live.on) {
    // Each household's test days come from the model trained on it.
    commands[2].args.push_back("--await-model");
    graph.insert(graph.end(), {"--exit-after-sessions", std::to_string(s.households.size())});
    std::vector<std::string> ingest{"--data", s.data_dir, "--await-model", "--realtime",
                                    learn::exact_flag_value(s.realtime)};
    ingest.insert(ingest.end(), households.begin(), households.end());
    commands.push_back({"graph", std::move(graph)});
    commands.push_back({"ingest", std::move(ingest)});
    return commands;
  }
  // Live: every day is predicted by the newest model, then learned from; the robot's clock
  // cuts the days and the sessions close every few days or at a new household.
  commands.push_back({"graph", std::move(graph)});
  std::vector<std::string> ingest{"--data",
                                  s.data_dir,
                                  "--live",
                                  "--day-start",
                                  s.live.day_start,
                                  "--days-per-session",
                                  std::to_string(s.live.days_per_session),
                                  "--state",
                                  s.live.ingest_state};
  if (s.live.await_model) {
    ingest.push_back("--await-model");
    commands[2].args.push_back("--await-model");  // predict: no model on the days it learned
  }
  commands.push_back({"ingest", std::move(ingest)});
  std::vector<std::string> robot{"--data",         s.data_dir,
                                 "--days",         s.live.days,
                                 "--max-days",     std::to_string(s.live.max_days),
                                 "--realtime",     learn::exact_flag_value(s.live.factor),
                                 "--wait-readers", "1"};
  robot.insert(robot.end(), households.begin(), households.end());
  commands.push_back({"robot-sim", std::move(robot)});
  return commands;
}

}  // namespace streak::launch
