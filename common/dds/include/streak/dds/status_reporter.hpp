// SPDX-License-Identifier: Apache-2.0
// StatusReporter: a service's counters, its heartbeat on streak/status (with the peers it has
// not authenticated with) and its rejects on streak/rejects (each also logged). Thread-safe:
// listener threads and the service thread count.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "streak/dds/writer.hpp"

namespace streak::dds {

class StatusReporter {
 public:
  static Result<std::unique_ptr<StatusReporter>> create(ServiceContext& ctx, std::string service);

  void count_received(std::uint64_t n = 1) { n_received_ += n; }
  void count_published(std::uint64_t n = 1) { n_published_ += n; }
  // Logs a warning, counts, and publishes a Reject naming where the input came from and why.
  void reject(const std::string& topic, const std::string& source, const std::string& reason);

  // Publishes a heartbeat if `period` passed since the last one (or always with force).
  void heartbeat(msg::ServiceState state, const std::string& detail, bool force = false);

  std::uint64_t n_received() const { return n_received_; }
  std::uint64_t n_published() const { return n_published_; }
  std::uint64_t n_rejected() const { return n_rejected_; }

 private:
  StatusReporter(const ServiceContext& ctx, std::string service,
                 std::unique_ptr<Writer<msg::ServiceStatusPubSubType>> status,
                 std::unique_ptr<Writer<msg::RejectPubSubType>> rejects);

  const ServiceContext& ctx_;
  std::string service_;
  std::unique_ptr<Writer<msg::ServiceStatusPubSubType>> status_;
  std::unique_ptr<Writer<msg::RejectPubSubType>> rejects_;
  std::atomic<std::uint64_t> n_received_{0};
  std::atomic<std::uint64_t> n_published_{0};
  std::atomic<std::uint64_t> n_rejected_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_beat_{};
  std::chrono::milliseconds period_{1000};
};

}  // namespace streak::dds
