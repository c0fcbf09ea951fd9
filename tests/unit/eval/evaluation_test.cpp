// SPDX-License-Identifier: Apache-2.0
// The rollout evaluation on hand-made days of the four-node scene (room 0, table 1, shelf 2,
// mug 3; only the mug is evaluated), with a scripted predictor that moves the mug at given
// times. Each case states the outcome per test step s that the expected counts add up. The
// evaluation on several threads gives exactly the one-thread counts.
#include "streak/eval/evaluation.hpp"

#include <map>
#include <memory>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "streak/eval/json.hpp"
#include "streak/eval/parallel_evaluation.hpp"

namespace streak::eval {

// Readable failures: gtest prints OutcomeCounts with this.
void PrintTo(const OutcomeCounts& c, std::ostream* os) {
  *os << "{correct " << c.n_moved_correct << ", wrong " << c.n_moved_wrong << ", missed "
      << c.n_moved_missed << ", fp " << c.n_unmoved_wrong << ", tn " << c.n_unmoved_correct << "}";
}

namespace {

using scene::kNoParent;

constexpr scene::NodeIndex kRoom = 0;
constexpr scene::NodeIndex kTable = 1;
constexpr scene::NodeIndex kShelf = 2;
constexpr Eigen::Index kMug = 3;

// Copies its input (LastSeen) except at the times of its timetable, where the mug row puts
// `probability` on the listed parent and the rest on the input's argmax. Records every call.
class TimetablePredictor : public RelocationPredictor {
 public:
  struct Move {
    scene::NodeIndex parent = kTable;
    float probability = 1.0f;
  };

  std::string name() const override { return "Timetable"; }

  Eigen::MatrixXf step(const Eigen::MatrixXf& edges, double time_min) override {
    inputs.push_back(edges);
    times.push_back(time_min);
    Eigen::MatrixXf out = edges;
    if (auto it = timetable.find(time_min); it != timetable.end()) {
      const scene::NodeIndex from = row_argmax(edges, kMug);
      out.row(kMug).setZero();
      out(kMug, from) = 1.0f - it->second.probability;
      out(kMug, it->second.parent) += it->second.probability;
    }
    outputs.push_back(out);
    return out;
  }

  std::map<double, Move> timetable;
  std::vector<Eigen::MatrixXf> inputs;
  std::vector<Eigen::MatrixXf> outputs;
  std::vector<double> times;
};

scene::ParentVector state(scene::NodeIndex mug_parent) {
  return {kNoParent, kRoom, kRoom, mug_parent};
}

// A day starting with the mug at `start`; sample k (time 10 (k + 1)) ends with the mug at
// after[k].
scene::Day day(scene::NodeIndex start, const std::vector<scene::NodeIndex>& after) {
  scene::Day d;
  scene::NodeIndex before = start;
  for (std::size_t k = 0; k < after.size(); ++k) {
    d.samples.push_back(
        scene::Sample{10.0 * static_cast<double>(k + 1), state(before), state(after[k])});
    before = after[k];
  }
  return d;
}

Eigen::MatrixXf mask() {
  Eigen::MatrixXf m = Eigen::MatrixXf::Zero(4, 4);
  m.row(kMug) << 1.0f, 1.0f, 1.0f, 0.0f;
  return m;
}

OutcomeCounts counts(std::int64_t correct, std::int64_t wrong, std::int64_t missed, std::int64_t fp,
                     std::int64_t tn) {
  return OutcomeCounts{correct, wrong, missed, fp, tn};
}

class EvaluationTest : public ::testing::Test {
 protected:
  EvaluationResult run(const std::vector<scene::Day>& days, std::int32_t n_lookahead,
                       double threshold = 0.0, std::span<const scene::NodeIndex> home = {}) {
    return evaluate(sut, days, mask(), home, EvaluationOptions{n_lookahead, {1.0, threshold}, {}});
  }

  TimetablePredictor sut;
};

TEST_F(EvaluationTest, CountsAMoveToThePredictedPlaceAsMovedCorrect) {
  sut.timetable[10] = {kShelf};
  const auto result = run({day(kTable, {kShelf})}, 2);
  EXPECT_EQ(result.by_lookahead[0], counts(1, 0, 0, 0, 0));
  EXPECT_EQ(result.by_lookahead[1], counts(1, 0, 0, 0, 0));
  EXPECT_DOUBLE_EQ(result.by_lookahead[0].moved_correct_percent(), 100.0);
}

TEST_F(EvaluationTest, CountsAMoveToAnotherPlaceAsMovedWrong) {
  sut.timetable[10] = {kRoom};
  const auto result = run({day(kTable, {kShelf})}, 1);
  EXPECT_EQ(result.by_lookahead[0], counts(0, 1, 0, 0, 0));
}

TEST_F(EvaluationTest, CountsAnUnpredictedMoveAsMovedMissed) {
  const auto result = run({day(kTable, {kShelf})}, 1);
  EXPECT_EQ(result.by_lookahead[0], counts(0, 0, 1, 0, 0));
  EXPECT_DOUBLE_EQ(result.by_lookahead[0].moved_missed_percent(), 100.0);
}

TEST_F(EvaluationTest, CountsAPredictedStayThatHappensAsUnmovedCorrect) {
  const auto result = run({day(kTable, {kTable})}, 1);
  EXPECT_EQ(result.by_lookahead[0], counts(0, 0, 0, 0, 1));
  EXPECT_DOUBLE_EQ(result.by_lookahead[0].unmoved_correct_percent(), 100.0);
}

TEST_F(EvaluationTest, CountsAPredictedMoveThatDoesNotHappenAsUnmovedWrong) {
  sut.timetable[10] = {kShelf};
  const auto result = run({day(kTable, {kTable})}, 1);
  EXPECT_EQ(result.by_lookahead[0], counts(0, 0, 0, 1, 0));
  EXPECT_DOUBLE_EQ(result.by_lookahead[0].unmoved_wrong_percent(), 100.0);
}

TEST_F(EvaluationTest, KeepsThePredictedDestinationOfTheFirstChangeWhenThePredictionMovesBack) {
  // Truth: table -> table (t10) -> shelf (t20) -> shelf (t30). Prediction: to the shelf at t20,
  // back to the table at t30.
  sut.timetable[20] = {kShelf};
  sut.timetable[30] = {kTable};
  const auto result = run({day(kTable, {kTable, kShelf, kShelf})}, 3);
  // s=0: both first change at step 1 to the shelf (step 2's return is ignored): tn, correct,
  //      correct. s=1: both move to the shelf at step 0: correct x3. s=2 (mug on the shelf):
  //      predicted to the table, truth stays: fp x3 (window of one step).
  EXPECT_EQ(result.by_lookahead[0], counts(1, 0, 0, 1, 1));
  EXPECT_EQ(result.by_lookahead[1], counts(2, 0, 0, 1, 0));
  EXPECT_EQ(result.by_lookahead[2], counts(2, 0, 0, 1, 0));
}

TEST_F(EvaluationTest, KeepsTheTrueDestinationOfTheFirstChangeWhenTheObjectMovesBack) {
  // Truth: table -> shelf (t10) -> table (t20). Prediction: the shelf at t10 only.
  sut.timetable[10] = {kShelf};
  const auto result = run({day(kTable, {kShelf, kTable})}, 2);
  // s=0: both to the shelf at step 0 (the return at step 1 is ignored): correct x2.
  // s=1 (mug on the shelf): the truth goes to the table, the prediction stays: missed.
  EXPECT_EQ(result.by_lookahead[0], counts(1, 0, 1, 0, 0));
  EXPECT_EQ(result.by_lookahead[1], counts(1, 0, 1, 0, 0));
}

TEST_F(EvaluationTest, TruncatesTheRolloutWindowAtTheEndOfEachDay) {
  // Two days of three samples; the mug moves in each day's last sample.
  const std::vector<scene::Day> days{day(kTable, {kTable, kTable, kShelf}),
                                     day(kShelf, {kShelf, kShelf, kTable})};
  const auto result = run(days, 12);
  // Windows of 3, 2, 1 steps per day, never into the next day.
  ASSERT_EQ(sut.times.size(), 12U);
  EXPECT_EQ(sut.times, (std::vector<double>{10, 20, 30, 20, 30, 30, 10, 20, 30, 20, 30, 30}));
  EXPECT_EQ(result.n_samples, 6);
  EXPECT_EQ(result.n_days, 2);
  // The move is seen at step 2 - s from step s: missed from k = 2 - s on.
  EXPECT_EQ(result.by_lookahead[0], counts(0, 0, 2, 0, 4));
  EXPECT_EQ(result.by_lookahead[1], counts(0, 0, 4, 0, 2));
  for (std::size_t k = 2; k < 12; ++k) {
    EXPECT_EQ(result.by_lookahead[k], counts(0, 0, 6, 0, 0)) << "lookahead " << k;
  }
}

TEST_F(EvaluationTest, CountsAPredictedMoveOnlyAboveTheConfidenceThreshold) {
  sut.timetable[10] = {kShelf, 0.6f};
  const std::vector<scene::Day> days{day(kTable, {kShelf})};
  EXPECT_EQ(run(days, 1, 0.0).by_lookahead[0], counts(1, 0, 0, 0, 0));
  EXPECT_EQ(run(days, 1, 0.5).by_lookahead[0], counts(1, 0, 0, 0, 0));
  // The probability must exceed the threshold: float32 0.6 itself is not enough.
  EXPECT_EQ(run(days, 1, static_cast<double>(0.6f)).by_lookahead[0], counts(0, 0, 1, 0, 0));
  EXPECT_EQ(run(days, 1, 0.7).by_lookahead[0], counts(0, 0, 1, 0, 0));
}

TEST_F(EvaluationTest, FeedsItsOwnOutputBackAsTheNextInput) {
  sut.timetable[10] = {kShelf, 0.6f};
  (void)run({day(kTable, {kTable, kTable})}, 2);
  ASSERT_EQ(sut.inputs.size(), 3U);  // s=0: two steps; s=1: one step
  EXPECT_TRUE(sut.inputs[0].isApprox(edges_from_parents(state(kTable)), 0.0f));
  EXPECT_TRUE(sut.inputs[1].isApprox(sut.outputs[0], 0.0f));
  EXPECT_FLOAT_EQ(sut.inputs[1](kMug, kShelf), 0.6f);
  EXPECT_FLOAT_EQ(sut.inputs[1](kMug, kTable), 0.4f);
  EXPECT_TRUE(sut.inputs[2].isApprox(edges_from_parents(state(kTable)), 0.0f));
}

TEST_F(EvaluationTest, BreaksMovesDownByChangeTypeRelativeToTheHomeLocation) {
  // Home: the table. Moves: leaves home, other, returns home; then a stay.
  const scene::ParentVector home = state(kTable);
  const auto result = run({day(kTable, {kShelf, kRoom, kTable, kTable})}, 1, 0.0, home);
  ASSERT_EQ(result.by_change_type.size(), 1U);
  const ChangeTypeCounts& cell = result.by_change_type[0];
  EXPECT_EQ(cell[static_cast<std::size_t>(scene::ChangeType::kLeavesHome)], counts(0, 0, 1, 0, 0));
  EXPECT_EQ(cell[static_cast<std::size_t>(scene::ChangeType::kOther)], counts(0, 0, 1, 0, 0));
  EXPECT_EQ(cell[static_cast<std::size_t>(scene::ChangeType::kReturnsHome)], counts(0, 0, 1, 0, 0));
  EXPECT_EQ(cell[static_cast<std::size_t>(scene::ChangeType::kNone)], counts(0, 0, 0, 0, 1));
  EXPECT_EQ(result.by_lookahead[0], counts(0, 0, 3, 0, 1));
}

TEST_F(EvaluationTest, SkipsTheBreakdownWithoutHomeLocations) {
  const auto result = run({day(kTable, {kShelf})}, 3);
  EXPECT_TRUE(result.by_change_type.empty());
  EXPECT_EQ(result.by_lookahead.size(), 3U);
  EXPECT_EQ(result.n_evaluated_nodes, 1);
}

TEST_F(EvaluationTest, SerialisesEveryCountAndPercentageToJson) {
  sut.timetable[10] = {kShelf};
  const scene::ParentVector home = state(kTable);
  auto result = run({day(kTable, {kShelf, kShelf})}, 2, 0.0, home);
  result.household = 0;
  const nlohmann::json j = result;
  EXPECT_EQ(j.at("predictor"), "Timetable");
  EXPECT_EQ(j.at("household"), 0);
  EXPECT_EQ(j.at("n_samples"), 2);
  ASSERT_EQ(j.at("lookahead").size(), 2U);
  const nlohmann::json& k0 = j.at("lookahead").at(0);
  EXPECT_EQ(k0.at("correct"), 1);
  EXPECT_EQ(k0.at("wrong"), 0);
  EXPECT_EQ(k0.at("missed"), 0);
  EXPECT_EQ(k0.at("fp"), 0);
  EXPECT_EQ(k0.at("tn"), 1);
  EXPECT_DOUBLE_EQ(k0.at("moved_correct_percent").get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(k0.at("unmoved_correct_percent").get<double>(), 100.0);
  EXPECT_EQ(j.at("by_change_type").at(0).at("leaves_home").at("correct"), 1);
  EXPECT_EQ(j.at("options").at("n_lookahead"), 2);
}

// The swept move ratios on one rollout give what an evaluation with each rule alone gives; the
// mug at 0.6 on its place and 0.4 elsewhere moves at ratios up to 2/3, and the ratio 1 of the
// sweep is the paper's argmax rule.
TEST_F(EvaluationTest, SweptMoveRatiosEqualAnEvaluationWithEachRule) {
  const std::vector<scene::Day> days = {day(kTable, {kShelf, kShelf, kTable, kTable}),
                                        day(kTable, {kTable, kRoom, kRoom})};
  sut.timetable[10] = {kShelf, 0.4f};
  sut.timetable[20] = {kRoom, 0.55f};
  sut.timetable[30] = {kRoom, 0.3f};
  const std::vector<double> ratios = {0.1, 0.5, 0.7, 1.0, 1.5};
  const EvaluationResult swept = evaluate(sut, days, mask(), {}, {3, {}, ratios});
  ASSERT_EQ(swept.by_ratio.size(), ratios.size());
  for (std::size_t r = 0; r < ratios.size(); ++r) {
    TimetablePredictor alone;
    alone.timetable = sut.timetable;
    const EvaluationResult expected = evaluate(alone, days, mask(), {}, {3, {ratios[r], 0.0}, {}});
    EXPECT_EQ(swept.by_ratio[r].move_ratio, ratios[r]);
    EXPECT_EQ(swept.by_ratio[r].by_lookahead, expected.by_lookahead) << "ratio " << ratios[r];
  }
  EXPECT_EQ(swept.by_ratio[3].by_lookahead, swept.by_lookahead);  // 1: the argmax rule
  // The ratios make a difference here: 0.1 moves the mug at 10 min, 1.5 not at 20.
  EXPECT_NE(swept.by_ratio[0].by_lookahead, swept.by_lookahead);
  EXPECT_NE(swept.by_ratio[4].by_lookahead, swept.by_lookahead);
}

TEST(ParallelEvaluationTest, GivesTheOneThreadCountsForAnyNumberOfThreads) {
  // Five days with moves, stays and returns; the predictor moves the mug at three times, one of
  // them below the threshold.
  const std::vector<scene::Day> days = {
      day(kTable, {kShelf, kShelf, kTable, kTable}), day(kShelf, {kShelf, kRoom, kTable}),
      day(kTable, {kTable, kTable, kTable, kShelf, kShelf}), day(kRoom, {kTable}),
      day(kTable, {kShelf, kRoom, kTable, kShelf, kTable, kTable})};
  const scene::ParentVector home = state(kTable);
  const EvaluationOptions options{4, {1.0, 0.3}, {0.5, 2.0}};
  const PredictorFactory make_predictor = [] {
    auto predictor = std::make_unique<TimetablePredictor>();
    predictor->timetable[10] = {kShelf};
    predictor->timetable[30] = {kTable, 0.9f};
    predictor->timetable[40] = {kRoom, 0.2f};
    return predictor;
  };
  const EvaluationResult serial = evaluate(*make_predictor(), days, mask(), home, options);
  ASSERT_EQ(serial.n_days, 5);
  ASSERT_GT(serial.by_lookahead[3].n_moved_correct, 0);
  ASSERT_GT(serial.by_lookahead[3].n_unmoved_wrong + serial.by_lookahead[3].n_moved_missed, 0);
  for (const std::int32_t n_threads : {1, 2, 3, 8}) {
    const EvaluationResult sut =
        evaluate_in_parallel(make_predictor, days, mask(), home, options, n_threads);
    EXPECT_EQ(sut.predictor, "Timetable");
    EXPECT_EQ(sut.n_days, serial.n_days) << n_threads << " threads";
    EXPECT_EQ(sut.n_samples, serial.n_samples) << n_threads << " threads";
    EXPECT_EQ(sut.n_evaluated_nodes, serial.n_evaluated_nodes) << n_threads << " threads";
    EXPECT_EQ(sut.by_lookahead, serial.by_lookahead) << n_threads << " threads";
    EXPECT_EQ(sut.by_change_type, serial.by_change_type) << n_threads << " threads";
    ASSERT_EQ(sut.by_ratio.size(), 2U);
    for (std::size_t r = 0; r < 2; ++r) {
      EXPECT_EQ(sut.by_ratio[r].by_lookahead, serial.by_ratio[r].by_lookahead)
          << n_threads << " threads, ratio " << sut.by_ratio[r].move_ratio;
    }
  }
}

TEST(ParallelEvaluationTest, EvaluatesNoDaysToEmptyCounts) {
  const PredictorFactory make_predictor = [] { return std::make_unique<TimetablePredictor>(); };
  const EvaluationResult sut = evaluate_in_parallel(make_predictor, {}, mask(), {}, {3, {}, {}}, 2);
  EXPECT_EQ(sut.n_days, 0);
  EXPECT_EQ(sut.by_lookahead, std::vector<OutcomeCounts>(3));
}

}  // namespace
}  // namespace streak::eval
