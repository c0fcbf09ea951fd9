// SPDX-License-Identifier: Apache-2.0
// streak-experiment --validation-days: the last N training days of every household become its
// evaluation days, the rest its training days, and its test days are gone. Checked on the split
// itself (which day lands where, day by day) and end to end: a run trains on exactly the first
// days' samples, scores exactly the validation days (the deterministic baselines' counts equal
// an evaluation on those days), records the split, and refuses a resume with another split.
#include "streak/experiment/validation_split.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "learn_fixture.hpp"
#include "streak/eval/baselines.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/eval/json.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/learn/session_sample.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;

bool same_day(const scene::Day& a, const scene::Day& b) {
  if (a.index != b.index || a.first_time_min != b.first_time_min ||
      a.samples.size() != b.samples.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const scene::Sample& x = a.samples[i];
    const scene::Sample& y = b.samples[i];
    if (x.time_min != y.time_min || x.before != y.before || x.after != y.after) return false;
  }
  return true;
}

bool contains_day(const std::vector<scene::Day>& days, const scene::Day& day) {
  for (const scene::Day& d : days) {
    if (same_day(d, day)) return true;
  }
  return false;
}

std::int64_t n_samples(const std::vector<scene::Day>& days) {
  std::int64_t n = 0;
  for (const scene::Day& day : days) n += static_cast<std::int64_t>(day.samples.size());
  return n;
}

nlohmann::json read_doc(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

// 2 households with 3 training days and 2 test days each.
scene::SyntheticConfig split_config() {
  scene::SyntheticConfig config;
  config.n_households = 2;
  config.n_train_days = 3;
  config.n_test_days = 2;
  return config;
}

const fs::path& split_dataset_dir() {
  static const fs::path dir = [] {
    const fs::path d = learn::testing::fresh_temp_dir("split_dataset");
    EXPECT_TRUE(scene::write_synthetic_dataset(d, split_config()).ok());
    return d;
  }();
  return dir;
}

TEST(ValidationSplit, LastTrainingDaysEvaluateAndTestDaysAreGone) {
  auto dataset = scene::load_dataset(split_dataset_dir());
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  for (const scene::Household& original : dataset->households) {
    ASSERT_EQ(original.train.size(), 3u);
    ASSERT_EQ(original.test.size(), 2u);
    auto split = validation_split(original, 1);
    ASSERT_TRUE(split.ok()) << split.error().message;
    ASSERT_EQ(split->train.size(), 2u);
    ASSERT_EQ(split->test.size(), 1u);
    EXPECT_TRUE(same_day(split->train[0], original.train[0]));
    EXPECT_TRUE(same_day(split->train[1], original.train[1]));
    EXPECT_TRUE(same_day(split->test[0], original.train[2]));  // evaluates on the last day
    EXPECT_EQ(split->home, original.home);
    for (const scene::Day& test_day : original.test) {
      EXPECT_FALSE(contains_day(split->train, test_day));
      EXPECT_FALSE(contains_day(split->test, test_day));
    }
    // Every training sample comes from the first two days, none from the validation day.
    const auto samples = learn::session_samples(*split, 0);
    EXPECT_EQ(static_cast<std::int64_t>(samples.size()),
              n_samples({original.train[0], original.train[1]}));
    for (const learn::SessionSample& s : samples) {
      ASSERT_LT(s.key.day, 2);
      const scene::Day& day = split->train[static_cast<std::size_t>(s.key.day)];
      EXPECT_EQ(s.sample, &day.samples[static_cast<std::size_t>(s.key.index)]);
      EXPECT_FALSE(same_day(day, original.train[2]));
    }
  }
}

TEST(ValidationSplit, NoSplitKeepsTheHousehold) {
  const scene::Household& original = learn::testing::tiny_dataset().households[0];
  auto same = validation_split(original, 0);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->train.size(), original.train.size());
  ASSERT_EQ(same->test.size(), original.test.size());
  EXPECT_TRUE(same_day(same->test[0], original.test[0]));
}

TEST(ValidationSplit, AtLeastOneTrainingDayMustStay) {
  const scene::Household& original = learn::testing::tiny_dataset().households[0];  // 2 days
  for (const std::int32_t n : {2, 5, -1}) {
    const auto sut = validation_split(original, n);
    ASSERT_FALSE(sut.ok()) << n;
    EXPECT_EQ(sut.error().code, ErrorCode::kConfig);
    EXPECT_NE(sut.error().message.find("--validation-days"), std::string::npos);
    EXPECT_NE(sut.error().message.find(original.name), std::string::npos);
  }
}

TEST(ValidationSplit, RunTrainsOnTheFirstDaysAndScoresExactlyTheValidationDays) {
  const fs::path out = learn::testing::fresh_temp_dir("split_run");
  RunOptions options;
  options.data_dir = split_dataset_dir();
  options.out_dir = out;
  options.strategies = {"finetuned"};
  options.n_epochs = 1;
  options.validation_days = 1;
  options.report = false;
  const Status status = run_experiment(options);
  ASSERT_TRUE(status.ok()) << status.error().message;

  auto dataset = scene::load_dataset(split_dataset_dir());
  ASSERT_TRUE(dataset.ok());
  const nlohmann::json results = read_doc(out / "finetuned" / "results.json");
  const nlohmann::json baselines = read_doc(out / "baselines" / "results.json");
  EXPECT_EQ(read_doc(out / "finetuned" / "settings.json").at("validation_days"), 1);
  EXPECT_EQ(baselines.at("settings").at("validation_days"), 1);
  const Eigen::MatrixXf mask = dataset->vocabulary.dynamic_mask();
  for (std::size_t k = 0; k < 2; ++k) {
    const scene::Household& original = dataset->households[k];
    const nlohmann::json& record = results.at("sessions").at(k);
    EXPECT_EQ(record.at("n_new_samples").get<std::int64_t>(),
              n_samples({original.train[0], original.train[1]}));
    for (const nlohmann::json& evaluation : record.at("evaluations")) {
      const scene::Household& seen =
          dataset->households[evaluation.at("household").get<std::size_t>()];
      EXPECT_EQ(evaluation.at("n_days"), 1);
      EXPECT_EQ(evaluation.at("n_samples").get<std::int64_t>(), n_samples({seen.train[2]}));
    }
    // The stored baseline counts are those of an evaluation on the validation day exactly.
    auto split = validation_split(original, 1);
    ASSERT_TRUE(split.ok());
    auto last_seen = std::move(eval::make_baselines(split->train, mask).front());
    const nlohmann::json expected =
        eval::evaluate_household(*last_seen, *split, static_cast<std::int32_t>(k), mask);
    const nlohmann::json& stored =
        baselines.at("households").at(original.name).at("evaluations").at(0);
    EXPECT_EQ(stored.at("predictor"), expected.at("predictor"));
    EXPECT_EQ(stored.at("lookahead"), expected.at("lookahead"));
  }

  options.validation_days = 0;  // a resume on the test days would mix two protocols
  options.baselines = false;
  const Status resume = run_experiment(options);
  ASSERT_FALSE(resume.ok());
  EXPECT_EQ(resume.error().code, ErrorCode::kConfig);
  EXPECT_NE(resume.error().message.find("validation_days"), std::string::npos)
      << resume.error().message;
}

}  // namespace
}  // namespace streak::experiment
