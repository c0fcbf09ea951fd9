// SPDX-License-Identifier: Apache-2.0
// Synthetic households: byte-identical output for a seed, different output for another seed,
// habits that differ between households, and files that pass the loader's validation.
#include "streak/scene/synthetic.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "scene_fixture.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::scene {
namespace {

namespace fs = std::filesystem;

// Relative path -> content of every file under dir.
std::map<std::string, std::string> read_tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    files[fs::relative(entry.path(), dir).string()] = text.str();
  }
  return files;
}

class SyntheticTest : public ::testing::Test {
 protected:
  testing::ScratchDir scratch_;
};

TEST_F(SyntheticTest, SameSeedGivesByteIdenticalFiles) {
  const SyntheticConfig sut;
  ASSERT_TRUE(write_synthetic_dataset(scratch_.path() / "a", sut).ok());
  ASSERT_TRUE(write_synthetic_dataset(scratch_.path() / "b", sut).ok());
  const auto a = read_tree(scratch_.path() / "a");
  // union_nodes.csv + 3 x (nodes.csv, days.csv, 8 train, 2 test)
  EXPECT_EQ(a.size(), 1U + 3U * 12U);
  EXPECT_EQ(a, read_tree(scratch_.path() / "b"));
}

TEST_F(SyntheticTest, OtherSeedGivesOtherDays) {
  SyntheticConfig sut;
  ASSERT_TRUE(write_synthetic_dataset(scratch_.path() / "a", sut).ok());
  sut.seed = 8;
  ASSERT_TRUE(write_synthetic_dataset(scratch_.path() / "b", sut).ok());
  EXPECT_NE(read_tree(scratch_.path() / "a").at("household0/train/000.csv"),
            read_tree(scratch_.path() / "b").at("household0/train/000.csv"));
}

TEST_F(SyntheticTest, WrittenDatasetPassesValidation) {
  SyntheticConfig sut;
  sut.n_households = 4;
  ASSERT_TRUE(write_synthetic_dataset(scratch_.path(), sut).ok());
  const auto dataset = load_dataset(scratch_.path());
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  ASSERT_EQ(dataset->households.size(), 4U);
  for (const Household& household : dataset->households) {
    EXPECT_EQ(household.train.size(), 8U);
    EXPECT_EQ(household.test.size(), 2U);
    EXPECT_GE(household.nodes.n_movable(), 12);
    for (const Day& day : household.train) {
      EXPECT_GT(day.n_moves, 0);
      EXPECT_GE(day.first_time_min, 360.0);
      EXPECT_LE(day.last_time_min, 1440.0);
      EXPECT_GT(day.samples.size(), 90U);
    }
  }
}

TEST_F(SyntheticTest, HouseholdsHaveDifferentHabits) {
  const auto sut = generate_synthetic_dataset(SyntheticConfig{});
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  ASSERT_EQ(sut->households.size(), 3U);
  // Time of the first move of each household's first day: the personas start at different hours.
  std::vector<double> first_move;
  for (const SyntheticHousehold& household : sut->households) {
    const SyntheticDay& day = household.days.front();
    for (const Observation& row : day.rows) {
      if (row.time_min > day.first_time_min) {
        first_move.push_back(row.time_min);
        break;
      }
    }
  }
  ASSERT_EQ(first_move.size(), 3U);
  EXPECT_NE(first_move[0], first_move[1]);
  EXPECT_NE(first_move[1], first_move[2]);
  // Scene variants: household 1 has a laptop, household 0 does not.
  const auto has = [](const SyntheticHousehold& household, std::string_view name) {
    return std::any_of(household.nodes.begin(), household.nodes.end(),
                       [name](const Node& node) { return node.class_name == name; });
  };
  EXPECT_FALSE(has(sut->households[0], "laptop"));
  EXPECT_TRUE(has(sut->households[1], "laptop"));
}

TEST_F(SyntheticTest, OutOfRangeConfigIsRejected) {
  SyntheticConfig sut;
  sut.n_households = 0;
  const auto written = write_synthetic_dataset(scratch_.path(), sut);
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().code, ErrorCode::kConfig);
}

}  // namespace
}  // namespace streak::scene
