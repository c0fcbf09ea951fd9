// SPDX-License-Identifier: Apache-2.0
// streak-experiment end to end on a tiny synthetic dataset (2 households, 2 training days, 1 test
// day, 1 epoch): `run` writes per-strategy results, checkpoints, the merged results.json and a
// report.md with Tables I-V; a rerun skips the completed sessions; a rerun with other settings
// is refused; joint can start at a later session and trains it as the full run did; `evaluate`
// scores a saved checkpoint; the evaluation threads change no result, in `run` or `evaluate`, and a
// negative count is refused before any file is read.
#include "streak/experiment/experiment.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "learn_fixture.hpp"

namespace streak::experiment {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

nlohmann::json read_doc(const std::filesystem::path& path) {
  return nlohmann::json::parse(read_text(path));
}

class ExperimentTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = learn::testing::fresh_temp_dir("experiment");
    const Status status = run_experiment(options());
    ASSERT_TRUE(status.ok()) << status.error().message;
  }
  static RunOptions options() {
    RunOptions o;
    o.out_dir = out_;
    o.synthetic = learn::testing::tiny_config();
    o.n_epochs = 1;
    o.overrides.beta = 4.0;
    return o;
  }
  static std::filesystem::path out_;
};
std::filesystem::path ExperimentTest::out_;

TEST_F(ExperimentTest, RunWritesResultsCheckpointsAndEveryTable) {
  for (const char* strategy : {"finetuned", "joint", "streak", "streak-paper"}) {
    const auto dir = out_ / strategy;
    EXPECT_TRUE(std::filesystem::exists(dir / "session_1.ckpt")) << strategy;
    EXPECT_TRUE(std::filesystem::exists(dir / "session_1.json")) << strategy;
    const auto doc = read_doc(dir / "results.json");
    ASSERT_EQ(doc.at("sessions").size(), 2u) << strategy;
    const auto& last = doc.at("sessions")[1];
    EXPECT_EQ(last.at("evaluations").size(), 2u);
    EXPECT_EQ(last.at("evaluations")[0].at("lookahead").size(), 12u);
    EXPECT_GT(last.value("train_seconds", 0.0), 0.0);
  }
  const auto merged = read_doc(out_ / "results.json");
  EXPECT_EQ(merged.at("strategies").size(), 4u);
  EXPECT_EQ(merged.at("baselines").at("households").size(), 2u);
  const std::string report = read_text(out_ / "report.md");
  for (const char* table :
       {"## Table I", "## Table II", "## Table III", "## Table IV", "## Table V",
        "LastSeen+StaticSemantic", "FreMEn state-conditioned", "5693", "(44.35)"}) {
    EXPECT_NE(report.find(table), std::string::npos) << table;
  }
  const auto streak = read_doc(out_ / "streak" / "results.json");
  EXPECT_TRUE(streak.at("sessions")[1].contains("memory"));
  EXPECT_GT(streak.at("sessions")[1].value("n_replay_samples", 0), 0);
}

TEST_F(ExperimentTest, RerunSkipsCompletedSessions) {
  const auto before = read_doc(out_ / "streak" / "results.json");
  RunOptions o = options();
  o.strategies = {"streak"};
  o.baselines = false;
  ASSERT_TRUE(run_experiment(o).ok());
  const auto after = read_doc(out_ / "streak" / "results.json");
  EXPECT_EQ(before.at("sessions"), after.at("sessions"));  // timings included: nothing reran
}

TEST_F(ExperimentTest, RerunWithOtherSettingsIsRefused) {
  RunOptions o = options();
  o.strategies = {"streak"};
  o.baselines = false;
  o.overrides.lambda = 80.0;
  const Status sut = run_experiment(o);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kConfig);
  EXPECT_NE(sut.error().message.find("lambda"), std::string::npos) << sut.error().message;
}

TEST_F(ExperimentTest, ReportRebuildsFromTheResultsFiles) {
  std::filesystem::remove(out_ / "report.md");
  ASSERT_TRUE(write_report({.out_dir = out_, .horizon_min = 20, .plots = false}).ok());
  EXPECT_NE(read_text(out_ / "report.md").find("horizon 20 min"), std::string::npos);
}

TEST_F(ExperimentTest, EvaluateScoresASavedCheckpoint) {
  EvaluateOptions o;
  o.checkpoint = out_ / "streak" / "session_1";
  o.data_dir = out_ / "data";
  std::ostringstream out;
  const Status sut = evaluate_checkpoint(o, out);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_NE(out.str().find("household1"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("| mean |"), std::string::npos);
  o.json = true;
  std::ostringstream json_out;
  ASSERT_TRUE(evaluate_checkpoint(o, json_out).ok());
  EXPECT_EQ(nlohmann::json::parse(json_out.str()).at("evaluations").size(), 2u);
}

TEST_F(ExperimentTest, JointFromALaterSessionTrainsThatSessionAsTheFullRunDid) {
  RunOptions o = options();
  o.out_dir = learn::testing::fresh_temp_dir("experiment_start_session");
  o.strategies = {"joint"};
  o.baselines = false;
  o.start_session = 1;
  const Status status = run_experiment(o);
  ASSERT_TRUE(status.ok()) << status.error().message;

  const auto full = read_doc(out_ / "joint" / "results.json").at("sessions");
  const auto late = read_doc(o.out_dir / "joint" / "results.json").at("sessions");
  ASSERT_EQ(late.size(), 2u);
  EXPECT_TRUE(late[0].value("skipped", false));
  EXPECT_TRUE(late[0].at("evaluations").empty());
  EXPECT_FALSE(std::filesystem::exists(o.out_dir / "joint" / "session_0.ckpt"));
  EXPECT_EQ(late[1].at("evaluations"), full[1].at("evaluations"));
  EXPECT_EQ(late[1].at("epoch_loss"), full[1].at("epoch_loss"));
  EXPECT_EQ(read_text(o.out_dir / "joint" / "session_1.ckpt"),
            read_text(out_ / "joint" / "session_1.ckpt"));
  const std::string report = read_text(o.out_dir / "report.md");
  EXPECT_NE(report.find("## Table I"), std::string::npos);

  ASSERT_TRUE(run_experiment(o).ok());  // a rerun resumes after the trained session
  EXPECT_EQ(read_doc(o.out_dir / "joint" / "results.json").at("sessions"), late);
}

TEST_F(ExperimentTest, OnlyJointCanStartAtALaterSession) {
  RunOptions o = options();
  o.out_dir = learn::testing::fresh_temp_dir("experiment_start_session_streak");
  o.strategies = {"streak"};
  o.start_session = 1;
  const Status sut = run_experiment(o);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kConfig);
  EXPECT_NE(sut.error().message.find("only joint"), std::string::npos) << sut.error().message;
  o.strategies = {"joint"};
  o.start_session = 2;  // two households: sessions 0 and 1
  EXPECT_FALSE(run_experiment(o).ok());
}

TEST(ExperimentThreadsTest, NegativeThreadsAreRefusedBeforeAnyFileIsRead) {
  RunOptions run;
  run.out_dir = learn::testing::fresh_temp_dir("experiment_threads_negative");
  run.data_dir = run.out_dir / "no_such_dataset";
  run.n_threads = -1;
  const Status run_status = run_experiment(run);
  ASSERT_FALSE(run_status.ok());
  EXPECT_EQ(run_status.error().code, ErrorCode::kConfig);
  EXPECT_NE(run_status.error().message.find("--threads"), std::string::npos);

  EvaluateOptions evaluate;
  evaluate.checkpoint = run.out_dir / "no_such_checkpoint";
  evaluate.data_dir = run.data_dir;
  evaluate.n_threads = -1;
  std::ostringstream out;
  const Status evaluate_status = evaluate_checkpoint(evaluate, out);
  ASSERT_FALSE(evaluate_status.ok());
  EXPECT_EQ(evaluate_status.error().code, ErrorCode::kConfig);
  EXPECT_EQ(evaluate_status.error().message, run_status.error().message);
}

TEST(ExperimentThreadsTest, EvaluationThreadsChangeNoResult) {
  const auto run_with = [](std::int32_t n_threads) {
    RunOptions o;
    o.out_dir = learn::testing::fresh_temp_dir(fmt::format("experiment_threads_{}", n_threads));
    o.synthetic = learn::testing::tiny_config();
    o.synthetic.n_test_days = 3;  // days to split among the threads
    o.n_epochs = 1;
    o.strategies = {"streak"};
    o.baselines = false;
    o.report = false;
    o.n_threads = n_threads;
    const Status status = run_experiment(o);
    EXPECT_TRUE(status.ok()) << status.error().message;
    return o.out_dir;
  };
  const auto sessions = [](const std::filesystem::path& out) {
    return read_doc(out / "streak" / "results.json").at("sessions");
  };
  const std::filesystem::path one_dir = run_with(1);
  const nlohmann::json one = sessions(one_dir);
  const nlohmann::json three = sessions(run_with(3));
  ASSERT_EQ(one.size(), 2u);
  ASSERT_EQ(three.size(), 2u);
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].at("evaluations"), three[k].at("evaluations")) << "session " << k;
    EXPECT_EQ(one[k].at("epoch_loss"), three[k].at("epoch_loss")) << "session " << k;
  }
  EXPECT_EQ(one[1].at("evaluations")[0].at("n_days"), 3);

  const auto evaluate_with = [&](std::int32_t n_threads) {
    EvaluateOptions o;
    o.checkpoint = one_dir / "streak" / "session_1";
    o.data_dir = one_dir / "data";
    o.json = true;
    o.n_threads = n_threads;
    std::ostringstream out;
    const Status status = evaluate_checkpoint(o, out);
    EXPECT_TRUE(status.ok()) << status.error().message;
    return nlohmann::json::parse(out.str()).at("evaluations");
  };
  EXPECT_EQ(evaluate_with(1), evaluate_with(3));
}

}  // namespace
}  // namespace streak::experiment
