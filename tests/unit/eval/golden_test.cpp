// SPDX-License-Identifier: Apache-2.0
// The golden test vector of algorithm.md section 5: the five baselines fitted on HOMER
// household0's 50 training days (108-node union vocabulary) and evaluated on its 10 test days
// must give exactly the integers of STREAK_SHARED_DIR/spec/golden/household0-baselines.json,
// for every lookahead 0-11. Data and golden file are read at test time; without them the test
// is skipped.
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "streak/eval/baselines.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/eval/json.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::eval {
namespace {

const std::filesystem::path kSharedDir{STREAK_SHARED_DIR};

class BaselineGoldenTest : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    const auto homer = kSharedDir / "homer";
    const auto golden = kSharedDir / "spec" / "golden" / "household0-baselines.json";
    if (!std::filesystem::exists(homer) || !std::filesystem::exists(golden)) return;
    auto dataset = scene::load_dataset(homer);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    dataset_ = std::make_unique<scene::Dataset>(std::move(dataset).value());
    std::ifstream in(golden);
    golden_ = std::make_unique<nlohmann::json>(nlohmann::json::parse(in));
  }
  static void TearDownTestSuite() {
    dataset_.reset();
    golden_.reset();
  }

  static std::unique_ptr<scene::Dataset> dataset_;
  static std::unique_ptr<nlohmann::json> golden_;
};

std::unique_ptr<scene::Dataset> BaselineGoldenTest::dataset_;
std::unique_ptr<nlohmann::json> BaselineGoldenTest::golden_;

TEST_P(BaselineGoldenTest, ReproducesThePublishedCountsAtEveryLookahead) {
  if (!dataset_ || !golden_) {
    GTEST_SKIP() << "HOMER data or golden file not found under " << kSharedDir
                 << " (needs homer/ and spec/golden/household0-baselines.json)";
  }
  const scene::Household& household = dataset_->households.at(0);
  ASSERT_EQ(household.name, "household0");
  ASSERT_EQ(dataset_->vocabulary.size(), 108);
  ASSERT_EQ(household.train.size(), 50U);
  ASSERT_EQ(household.test.size(), 10U);

  const Eigen::MatrixXf mask = dataset_->vocabulary.dynamic_mask();
  auto baselines = make_baselines(household.train, mask);
  Baseline* sut = nullptr;
  for (auto& b : baselines) {
    if (b->name() == GetParam()) sut = b.get();
  }
  ASSERT_NE(sut, nullptr) << "no baseline named " << GetParam();

  const EvaluationResult result = evaluate_household(*sut, household, 0, mask);
  ASSERT_EQ(result.household, 0);
  ASSERT_EQ(result.n_samples, 1105);
  ASSERT_EQ(result.n_evaluated_nodes, 77);

  const nlohmann::json& expected = golden_->at("household0").at(GetParam()).at("lookahead");
  ASSERT_EQ(expected.size(), result.by_lookahead.size());
  std::ostringstream differences;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const OutcomeCounts& got = result.by_lookahead[k];
    EXPECT_EQ(got.n_total(), 77 * 1105) << "lookahead " << k;
    const nlohmann::json got_json = got;
    for (const char* key : {"correct", "wrong", "missed", "fp", "tn"}) {
      const auto want = expected.at(k).at(key).get<std::int64_t>();
      const auto have = got_json.at(key).get<std::int64_t>();
      if (want != have) {
        differences << " k=" << k << " " << key << " " << have << " (golden " << want << ")";
      }
    }
  }
  EXPECT_TRUE(differences.str().empty()) << GetParam() << ":" << differences.str();
}

INSTANTIATE_TEST_SUITE_P(Household0, BaselineGoldenTest,
                         ::testing::Values("LastSeen", "StaticSemantic",
                                           "LastSeenAndStaticSemantic", "Fremen",
                                           "FremenStateConditioned"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

}  // namespace
}  // namespace streak::eval
