// SPDX-License-Identifier: Apache-2.0
// Supervisor: the launcher's children, restarted when they crash, like compose's
// `restart: on-failure`: a child that exits non-zero (or is killed) is started again with the
// same command line after a back-off (first_back_off, doubling, at most 16 times it), its log
// appended to; after
// max_restarts restarts of one service the run fails. A child that exits 0 is done.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace streak::launch {

class Supervisor {
 public:
  explicit Supervisor(int max_restarts = 10,
                      std::chrono::milliseconds first_back_off = std::chrono::seconds(1))
      : max_restarts_(max_restarts), first_back_off_(first_back_off) {}
  ~Supervisor() { stop_all(); }

  Status start(const std::string& name, std::vector<std::string> argv,
               const std::filesystem::path& log_file);
  // Restarts what crashed (when its back-off is over); an error once one has crashed
  // max_restarts + 1 times.
  Status poll();
  // True once `name` exited 0.
  bool done(const std::string& name) const;
  // SIGKILL `name` now (the chaos test's fault); poll() restarts it.
  void kill(const std::string& name);
  // Stops `name` (SIGTERM, then SIGKILL after the grace) and has poll() start it again at once,
  // logging why; counts as a restart, and does nothing once `name` used up its restarts.
  void restart(const std::string& name, const std::string& why);
  int restarts(const std::string& name) const;
  int total_restarts() const;
  void stop_all();

 private:
  struct Service {
    std::string name;
    std::vector<std::string> argv;
    std::filesystem::path log_file;
    std::optional<ChildProcess> child;  // empty while it waits to be restarted
    int restarts = 0;
    bool done = false;
    std::chrono::steady_clock::time_point restart_at;
  };
  Service* find(const std::string& name);
  const Service* find(const std::string& name) const;

  std::chrono::milliseconds back_off(int restarts) const;

  int max_restarts_;
  std::chrono::milliseconds first_back_off_;
  std::vector<Service> services_;
};

}  // namespace streak::launch
