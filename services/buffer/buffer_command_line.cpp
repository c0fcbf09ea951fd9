// SPDX-License-Identifier: Apache-2.0
// streak-buffer's options (see buffer_command_line.hpp).
#include "buffer_command_line.hpp"

namespace streak::services {

void add_buffer_options(CLI::App& app, BufferCommandLine& line) {
  BufferServiceConfig& config = line.config;
  dds::add_common_options(app, line.common, "buffer");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary)");
  app.add_option("--db", config.db_path, "SQLite database file (created if missing)")
      ->capture_default_str();
  app.add_flag("--create", config.initialise_empty_db,
               "start a new database in an existing empty (0-byte) file; without it such a file "
               "is refused, as a truncated database would be");
  app.add_option("--strategy", line.strategy,
                 "the trainer's preset: " + learn::strategy_presets_help())
      ->capture_default_str();
  app.add_option("--seed", config.seed, "the trainer's seed (random selection)")
      ->capture_default_str();
  learn::add_strategy_options(app, line.overrides);  // the trainer's flags; buffer ones used
  app.add_option("--chunk-size", config.chunk_size, "samples per training-set message")
      ->capture_default_str();
  app.add_flag("--inspect", line.inspect_only,
               "print the sessions and the memory per session, exit");
}

Result<BufferServiceConfig> buffer_config(const BufferCommandLine& line) {
  BufferServiceConfig config = line.config;
  if (config.data_dir.empty()) return make_error(ErrorCode::kConfig, "--data is required");
  auto configured = learn::configure_strategy(line.strategy, line.overrides);
  if (!configured) return configured.error();
  config.strategy = configured->strategy;
  config.buffer = configured->buffer;
  return config;
}

}  // namespace streak::services
