// SPDX-License-Identifier: Apache-2.0
// streak-buffer: the SQLite system of record for samples and the curated memory buffer.
#include <filesystem>
#include <iostream>

#include "buffer_command_line.hpp"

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
  streak::services::BufferCommandLine line;
  streak::services::add_buffer_options(app, line);
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    if (line.inspect_only) return inspect(line.config);
    auto config = streak::services::buffer_config(line);
    if (!config) return config.error();
    return streak::dds::run_service<streak::services::BufferService>(line.common, *config);
  });
}
