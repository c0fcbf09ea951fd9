# SPDX-License-Identifier: Apache-2.0
# streak-experiment: the paper's protocol (run), its tables and plots (report), checkpoint
# evaluation (evaluate), the summary over sweep directories (summarize) and the decision rule's
# calibration on validation days (calibrate). The commands live in the streak_experiment library so that tests can
# run them in process; main.cpp is the CLI.
streak_add_library(NAME experiment
  SOURCES
    src/calibrate.cpp
    src/evaluate.cpp
    src/io.cpp
    src/plots.cpp
    src/protocol.cpp
    src/report.cpp
    src/report_data.cpp
    src/seeds.cpp
    src/settings.cpp
    src/stats.cpp
    src/summary.cpp
    src/validation_split.cpp
  DEPS streak_learn streak_eval streak_model streak_scene nlohmann_json::nlohmann_json
       spdlog::spdlog fmt::fmt Boost::headers)
streak_add_executable(NAME streak-experiment
  SOURCES main.cpp
  DEPS streak_experiment streak_cli CLI11::CLI11 spdlog::spdlog)
