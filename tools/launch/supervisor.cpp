// SPDX-License-Identifier: Apache-2.0
// Restarting crashed children (see supervisor.hpp).
#include "supervisor.hpp"

#include <algorithm>
#include <utility>

#include <spdlog/spdlog.h>

namespace streak::launch {
std::chrono::milliseconds Supervisor::back_off(int restarts) const {
  return first_back_off_ * (1 << std::min(restarts, 4));
}

Status Supervisor::start(const std::string& name, std::vector<std::string> argv,
                         const std::filesystem::path& log_file) {
  auto child = ChildProcess::spawn(name, argv, log_file);
  if (!child) return child.error();
  spdlog::info("started streak-{} (pid {}), log {}", name, child->pid(), log_file.string());
  services_.push_back({name, std::move(argv), log_file, std::move(*child), 0, false, {}});
  return ok_status();
}

Status Supervisor::poll() {
  const auto now = std::chrono::steady_clock::now();
  for (Service& service : services_) {
    if (service.done) continue;
    if (service.child) {
      const auto code = service.child->poll();
      if (!code) continue;
      if (*code == 0) {
        service.done = true;
        service.child.reset();
        continue;
      }
      service.child.reset();
      if (service.restarts >= max_restarts_) {
        return make_error(ErrorCode::kState,
                          "streak-{} failed with exit code {} after {} restarts (see {})",
                          service.name, *code, service.restarts, service.log_file.string());
      }
      service.restart_at = now + back_off(service.restarts);
      spdlog::warn(
          "streak-{} exited with code {}; restarting it in {} s (restart {} of at most {})",
          service.name, *code, std::chrono::duration<double>(back_off(service.restarts)).count(),
          service.restarts + 1, max_restarts_);
      continue;
    }
    if (now < service.restart_at) continue;
    auto child = ChildProcess::spawn(service.name, service.argv, service.log_file, true);
    if (!child) return child.error();
    ++service.restarts;
    spdlog::info("restarted streak-{} (pid {})", service.name, child->pid());
    service.child = std::move(*child);
  }
  return ok_status();
}

bool Supervisor::done(const std::string& name) const {
  const Service* service = find(name);
  return service != nullptr && service->done;
}

void Supervisor::kill(const std::string& name) {
  if (Service* service = find(name); service != nullptr && service->child) {
    service->child->kill_now();
    spdlog::warn("killed streak-{} (SIGKILL)", name);
  }
}

void Supervisor::restart(const std::string& name, const std::string& why) {
  Service* service = find(name);
  if (service == nullptr || !service->child) return;
  if (service->restarts >= max_restarts_) {
    spdlog::error("streak-{}: {}; not restarted, it had its {} restarts", name, why, max_restarts_);
    return;
  }
  const int code = service->child->stop();
  service->child.reset();
  service->restart_at = std::chrono::steady_clock::now();
  spdlog::warn("streak-{}: {}; stopped it (exit code {}) to start it afresh", name, why, code);
}

int Supervisor::restarts(const std::string& name) const {
  const Service* service = find(name);
  return service != nullptr ? service->restarts : 0;
}

int Supervisor::total_restarts() const {
  int total = 0;
  for (const Service& service : services_) total += service.restarts;
  return total;
}

void Supervisor::stop_all() {
  for (Service& service : services_) {
    if (!service.child) continue;
    const int code = service.child->stop();
    spdlog::info("streak-{} stopped (exit code {})", service.name, code);
    service.child.reset();
  }
}

Supervisor::Service* Supervisor::find(const std::string& name) {
  return const_cast<Service*>(std::as_const(*this).find(name));
}

const Supervisor::Service* Supervisor::find(const std::string& name) const {
  for (const Service& service : services_) {
    if (service.name == name) return &service;
  }
  return nullptr;
}

}  // namespace streak::launch
