// SPDX-License-Identifier: Apache-2.0
// The bounded inbox: a push into a full inbox waits for a pop (the back-pressure a DDS listener
// passes on to a RELIABLE writer), and close() releases it, dropping the item.
#include "streak/dds/inbox.hpp"

#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace streak::dds {
namespace {

// Polls `condition` up to 10 s.
bool eventually(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

TEST(InboxTest, APushIntoAFullInboxWaitsForAPop) {
  Inbox<int> inbox(2);
  inbox.push(1);
  inbox.push(2);
  std::atomic<bool> pushed{false};
  std::thread listener([&] {
    inbox.push(3);
    pushed = true;
  });
  // The third push is inside push(), waiting for room, and has not returned.
  ASSERT_TRUE(eventually([&] { return inbox.n_waiting_pushes() == 1; }));
  EXPECT_FALSE(pushed.load());
  EXPECT_EQ(inbox.size(), 2u);
  EXPECT_EQ(inbox.pop(std::chrono::milliseconds(0)), 1);
  ASSERT_TRUE(eventually([&] { return pushed.load(); }));
  EXPECT_EQ(inbox.n_waiting_pushes(), 0u);
  listener.join();
  EXPECT_EQ(inbox.size(), 2u);
  EXPECT_EQ(inbox.pop(std::chrono::milliseconds(0)), 2);
  EXPECT_EQ(inbox.pop(std::chrono::milliseconds(0)), 3);
  EXPECT_FALSE(inbox.pop(std::chrono::milliseconds(0)).has_value());
}

TEST(InboxTest, CloseReleasesAWaitingPushAndDropsItsItem) {
  Inbox<int> inbox(1);
  inbox.push(1);
  std::atomic<bool> pushed{false};
  std::thread listener([&] {
    inbox.push(2);
    pushed = true;
  });
  ASSERT_TRUE(eventually([&] { return inbox.n_waiting_pushes() == 1; }));
  EXPECT_FALSE(pushed.load());
  inbox.close();
  ASSERT_TRUE(eventually([&] { return pushed.load(); }));
  listener.join();
  EXPECT_EQ(inbox.size(), 1u);
  EXPECT_EQ(inbox.pop(std::chrono::milliseconds(0)), 1);
  inbox.push(3);  // after close: dropped, never waits
  EXPECT_EQ(inbox.size(), 0u);
}

}  // namespace
}  // namespace streak::dds
