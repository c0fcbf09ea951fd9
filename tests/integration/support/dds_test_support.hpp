// SPDX-License-Identifier: Apache-2.0
// Test helpers for hermetic DDS tests: a loopback-only context on a private domain, a Collector
// that stores every sample of a topic, wait_until (a condition with a timeout instead of a fixed
// sleep), a temporary directory, and a background runner for a service.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "streak/dds/reader.hpp"

namespace streak::testing {

// A participant that talks over 127.0.0.1 only, on the test's own domain.
inline std::unique_ptr<dds::ServiceContext> loopback_context(int domain_id, const char* name) {
  dds::DdsConfig config;
  config.domain_id = domain_id;
  config.transport = dds::Transport::kLoopback;
  config.participant_name = name;
  auto ctx = dds::ServiceContext::create(config);
  EXPECT_TRUE(ctx.ok()) << (ctx.ok() ? "" : ctx.error().message);
  return ctx.ok() ? std::move(*ctx) : nullptr;
}

// Polls `condition` every 5 ms until it holds or `timeout` passes; returns its last value.
inline bool wait_until(const std::function<bool()>& condition,
                       std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return condition();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

template <class TypeSupportT>
class Collector {
 public:
  using Data = typename TypeSupportT::type;
  Collector(dds::ServiceContext& ctx, const dds::TopicDef<TypeSupportT>& def) {
    auto reader = dds::Reader<TypeSupportT>::create(ctx, def, [this](Data&& data) {
      std::lock_guard lock(mutex_);
      items_.push_back(std::move(data));
    });
    EXPECT_TRUE(reader.ok());
    if (reader.ok()) reader_ = std::move(*reader);
  }
  std::vector<Data> items() const {
    std::lock_guard lock(mutex_);
    return items_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  int matched() const { return reader_ ? reader_->matched() : 0; }

 private:
  mutable std::mutex mutex_;
  std::vector<Data> items_;
  std::unique_ptr<dds::Reader<TypeSupportT>> reader_;
};

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() /
            ("streak-test-" + std::to_string(seed()) + std::to_string(seed()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Runs service.run(stop) on a thread; stop() asks it to end and joins.
template <class Service>
class Background {
 public:
  explicit Background(Service& service)
      : thread_([this, &service] {
          status_ok_ = service.run(stop_).ok();
          finished_ = true;
        }) {}
  ~Background() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool ok() const { return status_ok_; }
  bool finished() const { return finished_; }  // run() returned, by stop() or by itself

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> status_ok_{false};
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

}  // namespace streak::testing
