// SPDX-License-Identifier: Apache-2.0
// streak-experiment over several seeds: `run --seeds` writes one complete experiment per seed
// (different weights, resumed per seed); the report over seeds is the mean ± sample sd of the
// seeds that have each cell, and `summarize` gives per session the mean, newest and backward
// transfer Moved Correct, best run first. The numbers are checked on hand-made results files
// where Moved Correct is exactly the "correct" count (correct + missed = 100). `calibrate` picks
// the move ratio with the best mean Moved Correct whose Unmoved Correct keeps the bound.
#include <fstream>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "learn_fixture.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/experiment/stats.hpp"
#include "streak/experiment/summary.hpp"
#include "streak/learn/strategy_checkpoint.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// An evaluation of household j with Moved Correct = correct % and Unmoved Correct = 100 %.
json evaluation(std::int32_t household, std::int64_t correct) {
  const json counts{
      {"correct", correct}, {"wrong", 0}, {"missed", 100 - correct}, {"fp", 0}, {"tn", 100}};
  return json{{"household", household}, {"lookahead", std::vector<json>(12, counts)}};
}

// A strategy results file whose session k scores Moved Correct correct[k][j] on household j.
void write_results(const fs::path& dir, const std::string& strategy, json settings,
                   const std::vector<std::vector<std::int64_t>>& correct) {
  settings["sessions"] = json::array({{{"household", "household0"}, {"fingerprint", "0"}},
                                      {{"household", "household1"}, {"fingerprint", "1"}}});
  json sessions = json::array();
  for (std::size_t k = 0; k < correct.size(); ++k) {
    json evaluations = json::array();
    for (std::size_t j = 0; j < correct[k].size(); ++j) {
      evaluations.push_back(evaluation(static_cast<std::int32_t>(j), correct[k][j]));
    }
    sessions.push_back({{"session", k},
                        {"n_train_samples", 100},
                        {"train_seconds", 60.0},
                        {"n_steps", 100},
                        {"evaluations", evaluations}});
  }
  const json doc{{"format", "streak-experiment-strategy-results"},
                 {"version", 1},
                 {"strategy", strategy},
                 {"settings", settings},
                 {"households", {"household0", "household1"}},
                 {"session_sizes", {100, 100}},
                 {"sessions", sessions}};
  write_text(dir / strategy / "results.json", doc.dump(1));
}

json settings(std::uint64_t seed, std::int32_t n_epochs) {
  return json{{"n_epochs", n_epochs}, {"seed", seed}, {"learning_rate", 0.001}};
}

json streak_settings(std::uint64_t seed, std::int32_t n_epochs, double lambda) {
  json s = settings(seed, n_epochs);
  s["lambda"] = lambda;
  s["beta"] = 10.0;
  return s;
}

// Three seeds of finetuned (seed 3 only got through LS0) and two of streak-paper (LS0 only):
//   finetuned MC_{k,j}: seed 1: LS0 {10}, LS1 {5, 30}; seed 2: LS0 {20}, LS1 {0, 50}; seed 3:
//   LS0 {30}. streak-paper: seed 1 LS0 {10}, seed 2 LS0 {20}.
fs::path write_multi_seed_run() {
  const fs::path out = learn::testing::fresh_temp_dir("seeds_by_hand");
  write_results(out / "seed_1", "finetuned", settings(1, 50), {{10}, {5, 30}});
  write_results(out / "seed_2", "finetuned", settings(2, 50), {{20}, {0, 50}});
  write_results(out / "seed_3", "finetuned", settings(3, 50), {{30}});
  write_results(out / "seed_1", "streak-paper", streak_settings(1, 50, 200.0), {{10}});
  write_results(out / "seed_2", "streak-paper", streak_settings(2, 50, 200.0), {{20}});
  return out;
}

// One seed of streak with other settings: MC LS0 {60}, LS1 {40, 80}.
fs::path write_single_seed_run() {
  const fs::path out = learn::testing::fresh_temp_dir("single_seed_by_hand");
  write_results(out, "streak", streak_settings(1, 10, 100.0), {{60}, {40, 80}});
  return out;
}

TEST(ExperimentSeeds, EachSeedIsACompleteExperimentWithItsOwnWeightsAndResume) {
  const fs::path out = learn::testing::fresh_temp_dir("seeds_run");
  RunOptions options;
  options.out_dir = out;
  options.synthetic = learn::testing::tiny_config();
  options.n_epochs = 1;
  options.strategies = {"finetuned", "streak"};
  options.seeds = {1, 2};
  const Status status = run_experiment(options);
  ASSERT_TRUE(status.ok()) << status.error().message;

  EXPECT_FALSE(fs::exists(out / "finetuned"));
  EXPECT_TRUE(fs::exists(out / "baselines" / "results.json"));  // seed-free: once, in OUT
  EXPECT_FALSE(fs::exists(out / "seed_1" / "baselines"));
  for (const char* strategy : {"finetuned", "streak"}) {
    auto first = learn::load_strategy_checkpoint(out / "seed_1" / strategy / "session_1");
    auto second = learn::load_strategy_checkpoint(out / "seed_2" / strategy / "session_1");
    ASSERT_TRUE(first.ok() && second.ok()) << strategy;
    EXPECT_FALSE(learn::testing::bitwise_equal(first->model.params, second->model.params))
        << strategy;
    const json settings_2 = json::parse(read_text(out / "seed_2" / strategy / "settings.json"));
    EXPECT_EQ(settings_2.at("seed"), 2) << strategy;
  }
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("**Mean ± sd over 2 seeds** (seed_1, seed_2)"), std::string::npos);
  EXPECT_NE(report.find(" ± "), std::string::npos);
  EXPECT_NE(read_text(out / "seed_2" / "report.md").find("STREAK experiment report: seed_2"),
            std::string::npos);

  // Resume per seed: nothing reruns for seeds 1 and 2, seed 3 runs from scratch.
  const std::string before = read_text(out / "seed_1" / "streak" / "results.json");
  options.seeds = {1, 2, 3};
  options.baselines = false;
  ASSERT_TRUE(run_experiment(options).ok());
  EXPECT_EQ(read_text(out / "seed_1" / "streak" / "results.json"), before);
  EXPECT_TRUE(fs::exists(out / "seed_3" / "streak" / "session_1.ckpt"));
  EXPECT_NE(read_text(out / "report.md").find("over 3 seeds"), std::string::npos);
}

TEST(ExperimentSeeds, ReportCellsAreMeanAndSampleSdOverTheSeedsThatHaveThem) {
  const fs::path out = write_multi_seed_run();
  ASSERT_TRUE(write_report({.out_dir = out, .horizon_min = 10, .plots = true}).ok());
  const std::string report = read_text(out / "report.md");
  for (const char* expected : {
           "**Evaluation days: TEST**",
           "**Mean ± sd over 3 seeds** (seed_1, seed_2, seed_3)",
           // Table II: 10, 20, 30 -> 20 ± 10; 5, 0 -> 2.5 ± 3.54; 30, 50 -> 40 ± 14.14.
           "| Finetuned_0 on D0 | 20.00 ± 10.00 (44.35) | - |",
           "| Finetuned_1 on D1 | 2.50 ± 3.54 [n=2] (8.69) | 40.00 ± 14.14 [n=2] (36.98) |",
           // Table III: 10 and 20 -> 15.00 ± 7.07 with the paper's STREAK number beside it.
           "| **STREAK** (streak-paper) | 15.00 ± 7.07 [n=2] (35.71) | – (27.73) |",
           // Table I after LS1: mean over households per seed 17.5 and 25; missed 82.5 and 75.
           "| Finetuned (lower bound) | LS1 | 21.25 ± 5.30 [n=2] | 0.00 ± 0.00 [n=2] | "
           "78.75 ± 5.30 [n=2] | 100.00 ± 0.00 [n=2] |",
       }) {
    EXPECT_NE(report.find(expected), std::string::npos) << expected << "\n" << report;
  }
  // Figures: mean and sd columns, drawn with error bars.
  const std::string fig3 = read_text(out / "plots" / "fig3.dat");
  EXPECT_NE(fig3.find("D0 2.5000 3.5355 15.0000 7.0711"), std::string::npos) << fig3;
  EXPECT_NE(fig3.find("D1 40.0000 14.1421 NaN 0"), std::string::npos) << fig3;
  const std::string script = read_text(out / "plots" / "plots.gp");
  EXPECT_NE(script.find("set style histogram errorbars"), std::string::npos);
  EXPECT_NE(script.find("using 1:2:3 with yerrorlines"), std::string::npos);
  // Every seed's own single-seed report.
  EXPECT_NE(read_text(out / "seed_1" / "report.md").find("| Finetuned_0 on D0 | 10.00 (44.35) |"),
            std::string::npos);
}

TEST(ExperimentSeeds, ReportSaysWhetherItShowsValidationOrTestDays) {
  const fs::path out = learn::testing::fresh_temp_dir("validation_by_hand");
  json s = settings(1, 50);
  s["validation_days"] = 10;
  write_results(out, "finetuned", s, {{10}});
  ASSERT_TRUE(write_report({.out_dir = out, .horizon_min = 10, .plots = false}).ok());
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("**Evaluation days: VALIDATION** (each household's last 10 training days"),
            std::string::npos);
  EXPECT_EQ(report.find(" ± "), std::string::npos);  // one seed: plain values
  EXPECT_NE(report.find("| Finetuned_0 on D0 | 10.00 (44.35) |"), std::string::npos);

  write_results(out, "joint", settings(1, 50), {{10}});  // scored on the test days
  ASSERT_TRUE(write_report({.out_dir = out, .horizon_min = 10, .plots = false}).ok());
  const std::string mixed = read_text(out / "report.md");
  EXPECT_NE(mixed.find("**Evaluation days: MIXED.**"), std::string::npos);
  EXPECT_NE(mixed.find("joint on each household's test days; finetuned on each household's "
                       "last 10 training days."),
            std::string::npos)
      << mixed;
}

TEST(ExperimentSeeds, SummarizeGivesBackwardTransferOverSeedsBestRunFirst) {
  const fs::path multi = write_multi_seed_run();
  const fs::path single = write_single_seed_run();
  std::ostringstream out;
  const Status status =
      summarize_runs({.out_dirs = {multi, single}, .horizon_min = 10, .json = true}, out);
  ASSERT_TRUE(status.ok()) << status.error().message;
  const json rows = json::parse(out.str()).at("rows");
  ASSERT_EQ(rows.size(), 3u);

  // Best last-session mean first; streak-paper never reached LS1 and comes last.
  EXPECT_EQ(rows[0].at("strategy"), "streak");
  EXPECT_EQ(rows[1].at("strategy"), "finetuned");
  EXPECT_EQ(rows[2].at("strategy"), "streak-paper");

  // Single seed: BWT_1 = 40 - 60, mean over households 60, newest 80.
  const json& single_ls1 = rows[0].at("sessions")[1];
  EXPECT_DOUBLE_EQ(single_ls1.at("backward_transfer").at("mean"), -20.0);
  EXPECT_TRUE(single_ls1.at("backward_transfer").at("sd").is_null());
  EXPECT_DOUBLE_EQ(single_ls1.at("mean_moved_correct").at("mean"), 60.0);
  EXPECT_DOUBLE_EQ(single_ls1.at("newest_moved_correct").at("mean"), 80.0);

  // Finetuned: BWT_1 per seed 5 - 10 = -5 and 0 - 20 = -20 -> -12.5 ± 15 / sqrt(2).
  const json& finetuned = rows[1];
  EXPECT_EQ(finetuned.at("n_seeds"), 3);
  const json& bwt = finetuned.at("sessions")[1].at("backward_transfer");
  EXPECT_DOUBLE_EQ(bwt.at("mean"), -12.5);
  EXPECT_NEAR(bwt.at("sd").get<double>(), 15.0 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(bwt.at("n"), 2);
  EXPECT_TRUE(finetuned.at("sessions")[0].at("backward_transfer").is_null());
  const json& ls0 = finetuned.at("sessions")[0].at("mean_moved_correct");
  EXPECT_DOUBLE_EQ(ls0.at("mean"), 20.0);
  EXPECT_DOUBLE_EQ(ls0.at("sd"), 10.0);
  EXPECT_EQ(ls0.at("n"), 3);
  EXPECT_DOUBLE_EQ(finetuned.at("last_session").at("moved_missed").at("mean"), 78.75);
  EXPECT_DOUBLE_EQ(finetuned.at("last_session").at("unmoved_correct").at("mean"), 100.0);

  // The settings that tell the rows apart.
  EXPECT_EQ(rows[0].at("differing_settings").at("lambda"), "100.0");
  EXPECT_EQ(rows[0].at("differing_settings").at("n_epochs"), "10");
  EXPECT_TRUE(rows[1].at("differing_settings").at("lambda").is_null());
  EXPECT_EQ(rows[2].at("differing_settings").at("lambda"), "200.0");
  EXPECT_FALSE(rows[0].at("differing_settings").contains("learning_rate"));

  std::ostringstream markdown;
  ASSERT_TRUE(summarize_runs({.out_dirs = {multi, single}, .horizon_min = 10}, markdown).ok());
  EXPECT_NE(markdown.str().find("| -12.50 ± 10.61 [n=2] |"), std::string::npos) << markdown.str();
  EXPECT_NE(markdown.str().find("| beta=10.0, lambda=100.0, n_epochs=10 |"), std::string::npos);
}

TEST(ExperimentSeeds, SummarizeRefusesADirectoryWithoutResults) {
  std::ostringstream out;
  const Status sut = summarize_runs(
      {.out_dirs = {learn::testing::fresh_temp_dir("summarize_empty")}, .horizon_min = 10}, out);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kIo);
  EXPECT_NE(sut.error().message.find("no results"), std::string::npos);
}

// Differences 1, 2, 3: t = 2 / (1 / sqrt 3) = 3.464 with 2 degrees of freedom, two-sided
// p = 1 - 3.464 / sqrt(2 + 3.464^2) = 0.0742 (Student's t with 2 df has a closed-form CDF).
TEST(ExperimentSeeds, ThePairedTestIsStudentsTOnTheDifferences) {
  const PairedTest sut = paired_t_test({1.0, 2.0, 3.0});
  EXPECT_EQ(sut.n, 3U);
  EXPECT_DOUBLE_EQ(sut.mean_difference, 2.0);
  EXPECT_DOUBLE_EQ(sut.sd_difference, 1.0);
  EXPECT_NEAR(sut.t, 2.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(sut.p, 1.0 - sut.t / std::sqrt(2.0 + sut.t * sut.t), 1e-12);
  EXPECT_TRUE(std::isnan(paired_t_test({1.0}).p));
  EXPECT_TRUE(std::isnan(paired_t_test({2.0, 2.0}).p)) << "no spread, no test";
}

// STREAK against finetuned over the seeds both completed: differences after LS1 (mean over the
// households) of 30 - 17.5 = 12.5 (seed 1) and 35 - 25 = 10 (seed 2), seed 3 unpaired.
TEST(ExperimentSeeds, ReportPairsTheStrategiesBySeed) {
  const fs::path out = learn::testing::fresh_temp_dir("paired_by_hand");
  write_results(out / "seed_1", "finetuned", settings(1, 50), {{10}, {5, 30}});
  write_results(out / "seed_2", "finetuned", settings(2, 50), {{20}, {0, 50}});
  write_results(out / "seed_1", "streak", streak_settings(1, 50, 0.0), {{20}, {20, 40}});
  write_results(out / "seed_2", "streak", streak_settings(2, 50, 0.0), {{30}, {30, 40}});
  write_results(out / "seed_3", "streak", streak_settings(3, 50, 0.0), {{30}, {30, 40}});
  ASSERT_TRUE(write_report({.out_dir = out, .horizon_min = 10, .plots = false}).ok());
  const std::string report = read_text(out / "report.md");
  const PairedTest expected = paired_t_test({12.5, 10.0});
  const std::string line = fmt::format(
      "| **STREAK** − Finetuned (lower bound) | seed_1, seed_2 | 11.25 | 1.77 | {:.2f} | {:.3g} |",
      expected.t, expected.p);
  EXPECT_NE(report.find("## Paired comparisons after LS1"), std::string::npos) << report;
  EXPECT_NE(report.find(line), std::string::npos) << line << "\n" << report;
}

// A run with --sweep-ratios records each ratio's counts beside the rule's; ratio 1 is the
// default (the paper's) rule, and calibrate reads the run.
TEST(ExperimentSeeds, ARunWithSweptRatiosRecordsTheirCountsForCalibrate) {
  const fs::path out = learn::testing::fresh_temp_dir("sweep_run");
  RunOptions options;
  options.out_dir = out;
  options.synthetic = learn::testing::tiny_config();
  options.n_epochs = 1;
  options.strategies = {"streak"};
  options.baselines = false;
  options.sweep_ratios = {0.05, 1.0};
  const Status status = run_experiment(options);
  ASSERT_TRUE(status.ok()) << status.error().message;
  const json doc = json::parse(read_text(out / "streak" / "results.json"));
  EXPECT_EQ(doc.at("settings").at("sweep_ratios"), json({0.05, 1.0}));
  std::int64_t more_moves = 0;
  for (const json& session : doc.at("sessions")) {
    for (const json& evaluation : session.at("evaluations")) {
      const json& swept = evaluation.at("by_move_ratio");
      ASSERT_EQ(swept.size(), 2U);
      EXPECT_EQ(swept[1].at("lookahead"), evaluation.at("lookahead"));
      more_moves += swept[0].at("lookahead")[0].at("fp").get<std::int64_t>() -
                    swept[1].at("lookahead")[0].at("fp").get<std::int64_t>();
    }
  }
  EXPECT_GT(more_moves, 0) << "ratio 0.05 predicts more moves than the argmax rule";
  std::ostringstream printed;
  ASSERT_TRUE(calibrate({.out_dir = out, .plots = false}, printed).ok());
  EXPECT_TRUE(fs::exists(out / "calibration.json"));
}

// Adds to every evaluation of the last session of OUT/SEED/streak/results.json the swept move
// ratios {ratio, moved correct of 100, unmoved correct of 1000}.
void add_sweep(const fs::path& results, const std::vector<std::tuple<double, int, int>>& sweep) {
  json doc = json::parse(read_text(results));
  for (json& evaluation : doc["sessions"].back()["evaluations"]) {
    json swept = json::array();
    for (const auto& [ratio, correct, unmoved_correct] : sweep) {
      const json counts{{"correct", correct},
                        {"wrong", 0},
                        {"missed", 100 - correct},
                        {"fp", 1000 - unmoved_correct},
                        {"tn", unmoved_correct}};
      swept.push_back({{"move_ratio", ratio}, {"lookahead", std::vector<json>(12, counts)}});
    }
    evaluation["by_move_ratio"] = swept;
  }
  write_text(results, doc.dump(1));
}

// Ratio 0.2 finds the most moves but drops Unmoved Correct below 99 %; 0.5 is the best of the
// others (mean over the two seeds 29 %, Unmoved Correct 99.1 %), above the paper's rule (21 %).
TEST(ExperimentSeeds, CalibrateChoosesTheBestMoveRatioThatKeepsUnmovedCorrect) {
  const fs::path out = learn::testing::fresh_temp_dir("calibrate_by_hand");
  for (const int seed : {1, 2}) {
    write_results(out / fmt::format("seed_{}", seed), "streak", streak_settings(seed, 50, 0.0),
                  {{60}, {40, 80}});
  }
  add_sweep(out / "seed_1" / "streak" / "results.json",
            {{0.2, 40, 980}, {0.5, 30, 992}, {1.0, 20, 998}});
  add_sweep(out / "seed_2" / "streak" / "results.json",
            {{0.2, 44, 981}, {0.5, 28, 990}, {1.0, 22, 999}});
  std::ostringstream printed;
  ASSERT_TRUE(calibrate({.out_dir = out, .plots = false}, printed).ok());
  const std::string report = read_text(out / "calibration.md");
  EXPECT_EQ(report, printed.str());
  for (const char* expected : {
           "| **STREAK** | 1 | 2 | 0.5 | 29.00 ± 1.41 | 99.10 ± 0.14 | 21.00 ± 1.41 | "
           "99.85 ± 0.07 |",
           "| 0.2 | 42.00 ± 2.83 | 98.05 ± 0.07 |",
           "| 0.5 (chosen) | 29.00 ± 1.41 | 99.10 ± 0.14 |",
       }) {
    EXPECT_NE(report.find(expected), std::string::npos) << expected << "\n" << report;
  }
  const json chosen = json::parse(read_text(out / "calibration.json"));
  EXPECT_EQ(chosen.at("chosen").at("streak").at("move_ratio"), 0.5);
  EXPECT_EQ(chosen.at("chosen").at("streak").at("n_seeds"), 2);
}

TEST(ExperimentSeeds, CalibrateRefusesARunWithoutSweptRatios) {
  const fs::path out = write_single_seed_run();
  std::ostringstream printed;
  const Status sut = calibrate({.out_dir = out, .plots = false}, printed);
  ASSERT_FALSE(sut.ok());
  EXPECT_NE(sut.error().message.find("no strategy result with swept move ratios"),
            std::string::npos)
      << sut.error().message;
  EXPECT_NE(printed.str().find("run with --sweep-ratios"), std::string::npos) << printed.str();
}

}  // namespace
}  // namespace streak::experiment
