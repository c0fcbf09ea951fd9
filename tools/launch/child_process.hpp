// SPDX-License-Identifier: Apache-2.0
// ChildProcess: one service started by the launcher (posix_spawn), its output to a log file,
// stopped with SIGTERM (then SIGKILL after a grace period) and always reaped.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "streak/core/result.hpp"

namespace streak::launch {

class ChildProcess {
 public:
  // The child's stdout and stderr go to log_file (appended to with `append`: a restart).
  static Result<ChildProcess> spawn(const std::string& name, const std::vector<std::string>& argv,
                                    const std::filesystem::path& log_file, bool append = false);
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;  // stops a child still running first
  ChildProcess(const ChildProcess&) = delete;
  ~ChildProcess();  // stops and reaps a child still running

  // Exit code if it has ended (128 + signal if killed), nullopt while running.
  std::optional<int> poll();
  // SIGTERM, wait up to grace, then SIGKILL; returns the exit code.
  int stop(std::chrono::milliseconds grace = std::chrono::seconds(5));
  // SIGKILL at once (a crash, as the restart tests make one); returns the exit code.
  int kill_now();
  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }

 private:
  ChildProcess(std::string name, pid_t pid) : name_(std::move(name)), pid_(pid) {}
  std::string name_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace streak::launch
