# SPDX-License-Identifier: Apache-2.0
# streak_scene: vocabulary, event logs, raw generator output, day assembly into samples, and the
# synthetic household generator.
streak_add_library(NAME scene
  SOURCES
    src/compact_form.cpp
    src/csv_reader.cpp
    src/dataset_source.cpp
    src/day_assembler.cpp
    src/day_log.cpp
    src/delta.cpp
    src/event_log.cpp
    src/gz_file.cpp
    src/household_nodes.cpp
    src/input_file.cpp
    src/json_scan.cpp
    src/live_clock.cpp
    src/live_days.cpp
    src/live_recorder.cpp
    src/load_dataset.cpp
    src/node_row.cpp
    src/observation.cpp
    src/raw_classes.cpp
    src/raw_routine.cpp
    src/sparsify.cpp
    src/synthetic_generator.cpp
    src/synthetic_scene.cpp
    src/synthetic_writer.cpp
    src/time_grid.cpp
    src/vocabulary.cpp
  DEPS streak_core Eigen3::Eigen nlohmann_json::nlohmann_json ZLIB::ZLIB)
