// SPDX-License-Identifier: Apache-2.0
// Vocabulary (union_nodes.csv) and household node lists: lookup, dynamic mask, evaluated nodes,
// initial state, and errors naming the file and line.
#include "streak/scene/vocabulary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene_fixture.hpp"

namespace streak::scene {
namespace {

using ::testing::HasSubstr;

class VocabularyTest : public ::testing::Test {
 protected:
  std::filesystem::path write_union() const {
    return scratch_.write("union_nodes.csv",
                          "union_index,id,class_name,category,movable,initial_relation,"
                          "initial_location_id,households\n"
                          "0,1,kitchen,Rooms,0,NONE,-1,0;1\n"
                          "1,3,cabinet,Furniture,0,INSIDE,1,0;1\n"
                          "2,10,mug,Props,1,INSIDE,3,0\n"
                          "3,11,knifeblock,Props,1,ON,3,1\n");
  }
  testing::ScratchDir scratch_;
};

TEST_F(VocabularyTest, LoadsUnionNodes) {
  const auto sut = load_vocabulary(write_union());
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->size(), 4);
  EXPECT_EQ(sut->node(2).class_name, "mug");
  EXPECT_EQ(sut->index_of(11), 3);
  EXPECT_FALSE(sut->index_of(99).has_value());
  EXPECT_EQ(sut->initial_state(), (ParentVector{kNoParent, 0, 1, 1}));
  EXPECT_EQ(sut->evaluated_nodes(), (std::vector<NodeIndex>{2, 3}));
}

TEST_F(VocabularyTest, DynamicMaskHasOnesOnMovableRowsOffTheDiagonal) {
  const auto sut = load_vocabulary(write_union());
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  const Eigen::MatrixXf mask = sut->dynamic_mask();
  ASSERT_EQ(mask.rows(), 4);
  ASSERT_EQ(mask.cols(), 4);
  EXPECT_EQ(mask.row(0).sum(), 0.0F);
  EXPECT_EQ(mask.row(1).sum(), 0.0F);
  EXPECT_EQ(mask.row(2).sum(), 3.0F);
  EXPECT_EQ(mask(2, 2), 0.0F);
  EXPECT_EQ(mask(3, 0), 1.0F);
}

TEST_F(VocabularyTest, UnknownInitialLocationNamesTheLine) {
  const auto path = scratch_.write("union_nodes.csv",
                                   "union_index,id,class_name,category,movable,initial_relation,"
                                   "initial_location_id,households\n"
                                   "0,1,kitchen,Rooms,0,NONE,-1,0\n"
                                   "1,3,cabinet,Furniture,0,INSIDE,42,0\n");
  const auto sut = load_vocabulary(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, HasSubstr("union_nodes.csv:3: unknown initial_location_id 42"));
}

TEST_F(VocabularyTest, HouseholdNodeMissingFromTheVocabularyNamesFileAndLine) {
  const auto vocabulary = load_vocabulary(write_union());
  ASSERT_TRUE(vocabulary.ok()) << vocabulary.error().message;
  const auto path = scratch_.write("nodes.csv",
                                   "index,id,class_name,category,movable\n"
                                   "0,1,kitchen,Rooms,0\n"
                                   "1,77,sofa,Furniture,0\n");
  const auto sut = load_household_nodes(path, *vocabulary);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_THAT(sut.error().message,
              HasSubstr("nodes.csv:3: node id 77 (sofa) is not in the vocabulary"));
}

TEST_F(VocabularyTest, HouseholdNodesMapOntoTheVocabulary) {
  const auto vocabulary = load_vocabulary(write_union());
  ASSERT_TRUE(vocabulary.ok()) << vocabulary.error().message;
  const auto path = scratch_.write("nodes.csv",
                                   "index,id,class_name,category,movable\n"
                                   "0,1,kitchen,Rooms,0\n"
                                   "1,3,cabinet,Furniture,0\n"
                                   "2,11,knifeblock,Props,1\n");
  const auto sut = load_household_nodes(path, *vocabulary);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->size(), 3);
  EXPECT_EQ(sut->vocabulary_index(2), 3);
  EXPECT_EQ(sut->vocabulary_index_of(11), 3);
  EXPECT_FALSE(sut->vocabulary_index_of(10).has_value());
  EXPECT_EQ(sut->n_movable(), 1);
}

TEST_F(VocabularyTest, MovableCategoriesFollowReaderPy) {
  EXPECT_FALSE(is_movable_category("Rooms"));
  EXPECT_FALSE(is_movable_category("Furniture"));
  EXPECT_FALSE(is_movable_category("Decor"));
  EXPECT_FALSE(is_movable_category("Appliances"));
  EXPECT_TRUE(is_movable_category("Props"));
  EXPECT_TRUE(is_movable_category("Food"));
}

}  // namespace
}  // namespace streak::scene
