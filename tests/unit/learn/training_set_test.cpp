// SPDX-License-Identifier: Apache-2.0
// The training-set rule on the tiny dataset: what each strategy adds to D_k, and that a set sent
// as one list (fresh then others, as the buffer publishes it) splits back into the same set.
#include "streak/learn/training_set.hpp"

#include <gtest/gtest.h>

#include "learn_fixture.hpp"

namespace streak::learn {
namespace {

std::vector<SampleKey> keys_of(const std::vector<SessionSample>& samples) {
  std::vector<SampleKey> keys;
  for (const SessionSample& sample : samples) keys.push_back(sample.key);
  return keys;
}

// M_0: every other sample of D_0, with a weight that is not 1.
std::vector<MemorySample> memory_of(const std::vector<SessionSample>& session) {
  std::vector<MemorySample> memory;
  for (std::size_t i = 0; i < session.size(); i += 2) {
    memory.push_back(
        MemorySample{session[i].key, 0.25, static_cast<std::int32_t>(i / 2), *session[i].sample});
  }
  return memory;
}

class TrainingSetTest : public ::testing::Test {
 protected:
  TrainingSetTest() : sessions_(testing::tiny_sessions()), memory_(memory_of(sessions_[0])) {}
  TrainingSet compose(Strategy strategy) const {
    return TrainingSet::compose(strategy, sessions_[1], std::span(sessions_).first(1), memory_);
  }
  std::vector<std::vector<SessionSample>> sessions_;
  std::vector<MemorySample> memory_;
};

TEST_F(TrainingSetTest, FinetunedTrainsOnTheNewSessionAlone) {
  const TrainingSet set = compose(Strategy::kFinetuned);
  EXPECT_EQ(keys_of(set.fresh), keys_of(sessions_[1]));
  EXPECT_TRUE(set.others.empty());
}

TEST_F(TrainingSetTest, JointAddsEveryPastSessionWithWeightOne) {
  const TrainingSet set = compose(Strategy::kJoint);
  EXPECT_EQ(keys_of(set.fresh), keys_of(sessions_[1]));
  EXPECT_EQ(keys_of(set.others), keys_of(sessions_[0]));
  for (const SessionSample& sample : set.others) EXPECT_EQ(sample.weight, 1.0f);
}

TEST_F(TrainingSetTest, StreakAddsTheMemoryWithItsBufferWeights) {
  const TrainingSet set = compose(Strategy::kStreak);
  ASSERT_EQ(set.others.size(), memory_.size());
  for (std::size_t i = 0; i < memory_.size(); ++i) {
    EXPECT_EQ(set.others[i].key, memory_[i].key);
    EXPECT_EQ(set.others[i].sample, &memory_[i].sample);
    EXPECT_EQ(set.others[i].weight, 0.25f);
  }
}

TEST_F(TrainingSetTest, ASetSentAsOneListSplitsBackIntoTheSameSet) {
  for (Strategy strategy : {Strategy::kFinetuned, Strategy::kJoint, Strategy::kStreak}) {
    const TrainingSet sent = compose(strategy);
    std::vector<SessionSample> received = sent.all();
    std::reverse(received.begin(), received.end());  // chunks may come in any order
    const TrainingSet split = TrainingSet::split(1, received);
    EXPECT_EQ(keys_of(split.fresh), keys_of(sent.fresh)) << strategy_name(strategy);
    EXPECT_EQ(keys_of(split.others), keys_of(sent.others)) << strategy_name(strategy);
  }
}

}  // namespace
}  // namespace streak::learn
