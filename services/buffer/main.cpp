// SPDX-License-Identifier: Apache-2.0
// streak-buffer: the SQLite system of record for samples and the curated memory buffer.
#include <filesystem>
#include <iostream>

#include "buffer_service.hpp"
#include "streak/dds/service_main.hpp"
#include "streak/learn/strategy_options.hpp"

namespace {

// --inspect: the sessions and the memory after every rebuild, from the database alone.
streak::Status inspect(const streak::services::BufferServiceConfig& config) {
  if (!std::filesystem::exists(config.db_path)) {
    return streak::make_error(streak::ErrorCode::kConfig, "{}: no such database", config.db_path);
  }
  auto store = streak::store::BufferStore::open(config.db_path, 0);
  if (!store) return store.error();
  auto sessions = (*store)->sessions();
  if (!sessions) return sessions.error();
  std::cout << "session  household       state          train samples\n";
  for (const auto& s : *sessions) {
    auto n = (*store)->count_samples(s.session, streak::scene::Split::kTrain);
    if (!n) return n.error();
    std::cout << fmt::format("{:>7}  {:<14}  {:<13}  {:>13}\n", s.session, s.household,
                             streak::store::session_state_name(s.state), *n);
  }
  auto log = (*store)->memory_log();
  if (!log) return log.error();
  std::cout << "\nafter session  from session  kept  of |D_j|\n";
  for (const auto& row : *log) {
    std::cout << fmt::format("{:>13}  {:>12}  {:>4}  {:>8}\n", row.after_session, row.session,
                             row.n_kept, row.n_source);
  }
  return streak::ok_status();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stores samples in SQLite, publishes training sets, curates the memory buffer.",
               "streak-buffer"};
  streak::dds::CommonOptions common;
  streak::services::BufferServiceConfig config;
  std::string strategy = "streak";
  streak::learn::StrategyOverrides overrides;
  bool inspect_only = false;
  streak::dds::add_common_options(app, common, "buffer");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary)");
  app.add_option("--db", config.db_path, "SQLite database file (created if missing)")
      ->capture_default_str();
  app.add_flag("--create", config.initialise_empty_db,
               "start a new database in an existing empty (0-byte) file; without it such a file "
               "is refused, as a truncated database would be");
  app.add_option("--strategy", strategy,
                 "the trainer's preset: streak, streak-paper, finetuned or joint")
      ->capture_default_str();
  app.add_option("--seed", config.seed, "the trainer's seed (random selection)")
      ->capture_default_str();
  streak::learn::add_strategy_options(app, overrides);  // the trainer's flags; buffer ones used
  app.add_option("--chunk-size", config.chunk_size, "samples per training-set message")
      ->capture_default_str();
  app.add_flag("--inspect", inspect_only, "print the sessions and the memory per session, exit");
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    if (inspect_only) return inspect(config);
    if (config.data_dir.empty()) {
      return streak::make_error(streak::ErrorCode::kConfig, "--data is required");
    }
    auto configured = streak::learn::configure_strategy(strategy, overrides);
    if (!configured) return configured.error();
    config.strategy = configured->strategy;
    config.buffer = configured->buffer;
    return streak::dds::run_service<streak::services::BufferService>(common, config);
  });
}
