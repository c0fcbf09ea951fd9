// SPDX-License-Identifier: Apache-2.0
// The first-move rule on a three-node scene (room 0, table 1, mug 2 on the table; the mug is the
// one evaluated row): a move needs another parent predicted by the decision rule (the argmax, or
// with a move ratio the best other parent against the current one) and a probability above the
// threshold, and the first one found stands.
#include "streak/eval/first_move.hpp"

#include <limits>
#include <utility>

#include <gtest/gtest.h>

namespace streak::eval {
namespace {

constexpr scene::NodeIndex kRoom = 0;
constexpr scene::NodeIndex kTable = 1;
constexpr scene::NodeIndex kMug = 2;

// The mug's row puts `probability` on `parent` and the rest on the table.
Eigen::MatrixXf mug_on(scene::NodeIndex parent, float probability) {
  Eigen::MatrixXf out = Eigen::MatrixXf::Zero(3, 3);
  out(kMug, kTable) = 1.0f - probability;
  out(kMug, parent) += probability;
  return out;
}

FirstMoveScorer mug_scorer(double threshold) {
  FirstMoveScorer scorer({kMug}, DecisionRule{1.0, threshold});
  scorer.start({scene::kNoParent, kRoom, kTable});
  return scorer;
}

TEST(FirstMoveTest, TheThresholdIsAProbabilityBelowOne) {
  EXPECT_TRUE(validate_threshold(0.0).ok());
  EXPECT_TRUE(validate_threshold(0.99).ok());
  EXPECT_FALSE(validate_threshold(1.0).ok());
  EXPECT_FALSE(validate_threshold(-0.1).ok());
}

TEST(FirstMoveTest, TheMoveRatioIsFiniteAndPositive) {
  EXPECT_TRUE(validate_rule({}).ok());
  EXPECT_TRUE(validate_rule({0.05, 0.0}).ok());
  EXPECT_FALSE(validate_rule({0.0, 0.0}).ok());
  EXPECT_FALSE(validate_rule({std::numeric_limits<double>::infinity(), 0.0}).ok());
  EXPECT_FALSE(validate_rule({1.0, 1.0}).ok());
}

// The mug at 0.6 on the table and 0.4 in the room: the paper's rule keeps it, a ratio up to 2/3
// moves it to the room.
TEST(FirstMoveTest, AMoveRatioBelowOneMovesANodeItsCurrentParentStillHolds) {
  for (const auto& [ratio, moves] : {std::pair{1.0, false}, {0.7, false}, {0.6, true}}) {
    FirstMoveScorer scorer({kMug}, DecisionRule{ratio, 0.0});
    scorer.start({scene::kNoParent, kRoom, kTable});
    scorer.score(mug_on(kRoom, 0.4f), 0);
    ASSERT_EQ(scorer.move(0).has_value(), moves) << "ratio " << ratio;
    if (moves) {
      EXPECT_EQ(scorer.move(0)->location, kRoom);
      EXPECT_EQ(scorer.move(0)->probability, 0.4f);
    }
  }
}

// The room at 0.55 beats the table's 0.45: the paper's rule moves the mug, a ratio of 1.5 does
// not (0.55 < 1.5 x 0.45).
TEST(FirstMoveTest, AMoveRatioAboveOneAsksForMoreThanABetterParent) {
  FirstMoveScorer paper = mug_scorer(0.0);
  paper.score(mug_on(kRoom, 0.55f), 0);
  EXPECT_TRUE(paper.move(0).has_value());
  FirstMoveScorer strict({kMug}, DecisionRule{1.5, 0.0});
  strict.start({scene::kNoParent, kRoom, kTable});
  strict.score(mug_on(kRoom, 0.55f), 0);
  EXPECT_FALSE(strict.move(0).has_value());
}

TEST(FirstMoveTest, StayingPutIsNoMove) {
  FirstMoveScorer scorer = mug_scorer(0.0);
  scorer.score(mug_on(kTable, 1.0f), 0);
  EXPECT_FALSE(scorer.move(0).has_value());
  EXPECT_EQ(scorer.n_open(), 1U);
}

TEST(FirstMoveTest, AMoveMustExceedTheThreshold) {
  FirstMoveScorer scorer = mug_scorer(static_cast<double>(0.6f));
  scorer.score(mug_on(kRoom, 0.6f), 0);  // equal is not above
  EXPECT_FALSE(scorer.move(0).has_value());
  scorer.score(mug_on(kRoom, 0.7f), 1);
  ASSERT_TRUE(scorer.move(0).has_value());
  EXPECT_EQ(scorer.move(0)->step, 1);
  EXPECT_EQ(scorer.move(0)->location, kRoom);
  EXPECT_EQ(scorer.move(0)->probability, 0.7f);
  EXPECT_EQ(scorer.n_open(), 0U);
}

TEST(FirstMoveTest, TheFirstMoveIsNeverRevised) {
  FirstMoveScorer scorer = mug_scorer(0.0);
  scorer.score(mug_on(kRoom, 1.0f), 0);
  scorer.score(mug_on(kTable, 1.0f), 1);  // back on the table
  ASSERT_TRUE(scorer.move(0).has_value());
  EXPECT_EQ(scorer.move(0)->step, 0);
  EXPECT_EQ(scorer.move(0)->location, kRoom);
}

TEST(FirstMoveTest, StartingAgainReopensEveryRow) {
  FirstMoveScorer scorer = mug_scorer(0.0);
  scorer.score(mug_on(kRoom, 1.0f), 0);
  scorer.start({scene::kNoParent, kRoom, kRoom});
  EXPECT_EQ(scorer.start_location(0), kRoom);
  EXPECT_FALSE(scorer.move(0).has_value());
  EXPECT_EQ(scorer.n_open(), 1U);
}

}  // namespace
}  // namespace streak::eval
