// SPDX-License-Identifier: Apache-2.0
// Inbox<T>: the queue between DDS listener threads (producers) and a service's own thread (the
// consumer), so services never do work or block inside a Fast DDS callback, except on a full
// inbox: push() then waits for room, so the listener stops taking samples, the reader's bounded
// history fills and a RELIABLE writer is held back instead of the queue growing without limit.
// close() (a service's destructor) ends the waiting: items pushed after it are dropped.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

namespace streak::dds {

inline constexpr std::size_t kInboxCapacity = 4096;

template <class T>
class Inbox {
 public:
  explicit Inbox(std::size_t capacity = kInboxCapacity) : capacity_(capacity) {}

  void push(T item) {
    {
      std::unique_lock lock(mutex_);
      ++n_waiting_;
      room_.wait(lock, [this] { return items_.size() < capacity_ || closed_; });
      --n_waiting_;
      if (closed_) return;
      items_.push_back(std::move(item));
    }
    ready_.notify_one();
  }

  // The oldest item, or nullopt after `timeout` without one.
  std::optional<T> pop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, timeout, [this] { return !items_.empty(); })) return std::nullopt;
    T item = std::move(items_.front());
    items_.pop_front();
    lock.unlock();
    room_.notify_one();
    return item;
  }

  // Releases a push() waiting for room; later items are dropped (the consumer is gone).
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    room_.notify_all();
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  std::size_t capacity() const { return capacity_; }
  // Pushes waiting for room now (listener threads the inbox holds back).
  std::size_t n_waiting_pushes() const {
    std::lock_guard lock(mutex_);
    return n_waiting_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable room_;
  std::deque<T> items_;
  std::size_t n_waiting_ = 0;
  bool closed_ = false;
};

}  // namespace streak::dds
