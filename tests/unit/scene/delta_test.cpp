// SPDX-License-Identifier: Apache-2.0
// Delta helpers: changed nodes between two states and per-node change types against home.
#include "streak/scene/delta.hpp"

#include <gtest/gtest.h>

namespace streak::scene {
namespace {

class DeltaTest : public ::testing::Test {
 protected:
  // Node 0 is a room; 1, 2, 3 are places; 4..7 are objects whose home is place 1.
  const ParentVector home_{kNoParent, 0, 0, 0, 1, 1, 1, 1};
};

TEST_F(DeltaTest, ChangedNodesListsEveryNodeWithANewParent) {
  const ParentVector before{kNoParent, 0, 0, 0, 1, 2, 1, 3};
  const ParentVector after{kNoParent, 0, 0, 0, 2, 2, 1, 1};
  EXPECT_EQ(changed_nodes(before, after), (std::vector<NodeIndex>{4, 7}));
  EXPECT_TRUE(changed_nodes(before, before).empty());
}

TEST_F(DeltaTest, ChangeTypesSeparateLeavingReturningAndOtherMoves) {
  Sample sut;
  sut.before = {kNoParent, 0, 0, 0, 1, 2, 2, 1};
  sut.after = {kNoParent, 0, 0, 0, 2, 1, 3, 1};
  const auto types = change_types(sut, home_);
  EXPECT_EQ(types[0], ChangeType::kNone);
  EXPECT_EQ(types[4], ChangeType::kLeavesHome);
  EXPECT_EQ(types[5], ChangeType::kReturnsHome);
  EXPECT_EQ(types[6], ChangeType::kOther);
  EXPECT_EQ(types[7], ChangeType::kNone);
}

TEST_F(DeltaTest, HomeIsTheFirstGraphOfTheFirstTrainingDay) {
  Day day;
  day.first_state = home_;
  day.samples.push_back(Sample{370.0, {kNoParent, 0, 0, 0, 2, 1, 1, 1}, home_});
  EXPECT_EQ(home_locations(day), home_);
}

}  // namespace
}  // namespace streak::scene
