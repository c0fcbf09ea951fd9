// SPDX-License-Identifier: Apache-2.0
// streak-predict: the newest model + every graph state tick -> which objects move, where, when.
#include "predict_command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Predicts object relocations for every graph state and request.", "streak-predict"};
  streak::services::PredictCommandLine line;
  streak::services::add_predict_options(app, line);
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto config = streak::services::predict_config(line);
    if (!config) return config.error();
    return streak::dds::run_service<streak::services::PredictService>(line.common, *config);
  });
}
