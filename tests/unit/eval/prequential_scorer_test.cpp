// SPDX-License-Identifier: Apache-2.0
// The online scorer against the offline evaluation: random days of a seven-node scene (room 0,
// furniture 1-3, objects 4-6, the objects evaluated) and a fixed pseudo-random predictor, rolled
// out on every tick for the full L steps as the predict service does; the scorer's counts must
// equal evaluate()'s at every lookahead, short days (fewer samples than L) and the shortened
// windows at the end of each day included. Then how model versions split a day, when a day
// closes, a restored open day, and a gap in the ticks.
#include "streak/eval/prequential_scorer.hpp"

#include <random>

#include <gtest/gtest.h>

#include "streak/eval/evaluation.hpp"
#include "streak/eval/first_move.hpp"

namespace streak::eval {
namespace {

constexpr std::int32_t kNodes = 7;
constexpr std::int32_t kL = scene::kMaxLookahead;
constexpr double kDt = 10.0;

// Moves object rows to a furniture chosen by a hash of (time, row, input argmax) about a third
// of the time, with probability 0.7; copies the input otherwise. Deterministic in its inputs.
class HashPredictor : public RelocationPredictor {
 public:
  std::string name() const override { return "Hash"; }
  Eigen::MatrixXf step(const Eigen::MatrixXf& edges, double time_min) override {
    Eigen::MatrixXf out = edges;
    for (Eigen::Index row = 4; row < kNodes; ++row) {
      const scene::NodeIndex from = row_argmax(edges, row);
      const std::uint64_t hash =
          mix(static_cast<std::uint64_t>(time_min) * 1000003ULL +
              static_cast<std::uint64_t>(row) * 101ULL + static_cast<std::uint64_t>(from));
      if (hash % 3 != 0) continue;
      out.row(row).setZero();
      out(row, from) = 0.3f;
      out(row, static_cast<Eigen::Index>(1 + (hash >> 8) % 3)) += 0.7f;
    }
    return out;
  }

 private:
  // splitmix64's finaliser: neighbouring inputs give unrelated outputs.
  static std::uint64_t mix(std::uint64_t x) {
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }
};

Eigen::MatrixXf dynamic_mask() {
  Eigen::MatrixXf mask = Eigen::MatrixXf::Zero(kNodes, kNodes);
  mask.block(4, 1, 3, 3).setOnes();
  return mask;
}

// A day of n_samples steps of dt from 10 min; each object moves with probability 1/4 per step.
scene::Day random_day(std::mt19937& rng, std::int32_t n_samples) {
  scene::ParentVector state = {scene::kNoParent, 0, 0, 0, 1, 2, 3};
  std::uniform_int_distribution<int> furniture(1, 3);
  std::bernoulli_distribution moves(0.25);
  scene::Day day;
  for (std::int32_t k = 0; k < n_samples; ++k) {
    scene::ParentVector next = state;
    for (std::size_t object = 4; object < kNodes; ++object) {
      if (moves(rng)) next[object] = furniture(rng);
    }
    day.samples.push_back({kDt * (k + 1), state, next});
    state = std::move(next);
  }
  return day;
}

// The day's ticks 0 .. n_samples (tick k's state is sample k's before-state, the last tick the
// last after-state), each with the predictor's full L-step rollout from it, as streak-predict
// publishes them; the last tick marks the day's end if `mark_end`.
std::vector<ScoredTick> ticks_of(const scene::Day& day, std::int32_t day_index,
                                 RelocationPredictor& predictor, bool mark_end,
                                 std::uint32_t model_version = 1) {
  FirstMoveScorer first_moves(evaluated_rows(dynamic_mask()), DecisionRule{});
  std::vector<ScoredTick> ticks;
  const std::size_t n_ticks = day.samples.size() + 1;
  for (std::size_t s = 0; s < n_ticks; ++s) {
    ScoredTick tick;
    tick.day = {"household0", 0, scene::Split::kTest, day_index};
    tick.tick = static_cast<std::uint32_t>(s);
    tick.time_min = kDt * static_cast<double>(s);
    tick.day_end = mark_end && s + 1 == n_ticks;
    tick.state = s < day.samples.size() ? day.samples[s].before : day.samples.back().after;
    tick.model_version = model_version;
    first_moves.start(tick.state);
    Eigen::MatrixXf edges = edges_from_parents(tick.state);
    for (std::int32_t i = 0; i < kL; ++i) {
      edges = predictor.step(edges, tick.time_min + (i + 1) * kDt);
      first_moves.score(edges, i);
    }
    for (std::size_t e = 0; e < first_moves.rows().size(); ++e) {
      if (const auto& move = first_moves.move(e)) {
        const scene::NodeIndex node = first_moves.rows()[e];
        tick.moves.push_back({node, tick.state[static_cast<std::size_t>(node)], move->location,
                              move->probability, move->step});
      }
    }
    ticks.push_back(std::move(tick));
  }
  return ticks;
}

std::vector<OutcomeCounts> sum_by_lookahead(const std::vector<DayScore>& scores) {
  std::vector<OutcomeCounts> sum(kL);
  for (const DayScore& score : scores) {
    for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += score.by_lookahead[k];
  }
  return sum;
}

class PrequentialScorerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937 rng(7);
    for (const std::int32_t n_samples : {30, 5, 1, 18, kL, kL + 1}) {
      days_.push_back(random_day(rng, n_samples));
    }
  }

  PrequentialScorer make_scorer() const {
    return PrequentialScorer(evaluated_rows(dynamic_mask()), kNodes, kL);
  }

  // Feeds every day's ticks; returns the closed days' scores.
  std::vector<DayScore> feed_all(PrequentialScorer& sut, bool mark_end) {
    std::vector<DayScore> closed;
    for (std::size_t d = 0; d < days_.size(); ++d) {
      for (ScoredTick& tick :
           ticks_of(days_[d], static_cast<std::int32_t>(d), predictor_, mark_end)) {
        for (DayScore& score : sut.add(std::move(tick))) closed.push_back(std::move(score));
      }
    }
    return closed;
  }

  std::vector<scene::Day> days_;
  HashPredictor predictor_;
};

TEST_F(PrequentialScorerTest, CountsEqualTheOfflineEvaluationAtEveryLookahead) {
  PrequentialScorer sut = make_scorer();
  const std::vector<DayScore> closed = feed_all(sut, true);
  const EvaluationResult offline = evaluate(predictor_, days_, dynamic_mask(), {});

  ASSERT_EQ(closed.size(), days_.size());  // one version, every day closed by its last tick
  std::int64_t n_ticks = 0;
  for (std::size_t d = 0; d < closed.size(); ++d) {
    EXPECT_EQ(closed[d].day.day, static_cast<std::int32_t>(d));
    EXPECT_EQ(closed[d].n_ticks, static_cast<std::int64_t>(days_[d].samples.size()));
    n_ticks += closed[d].n_ticks;
  }
  EXPECT_EQ(n_ticks, offline.n_samples);
  const std::vector<OutcomeCounts> online = sum_by_lookahead(closed);
  ASSERT_EQ(online.size(), offline.by_lookahead.size());
  for (std::size_t k = 0; k < online.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(online[k], offline.by_lookahead[k]);
  }
  // The case is not trivial: every outcome occurs.
  for (const std::size_t k : {std::size_t{0}, std::size_t{kL - 1}}) {
    SCOPED_TRACE(k);
    const OutcomeCounts& c = offline.by_lookahead[k];
    EXPECT_GT(c.n_moved_correct, 0);
    EXPECT_GT(c.n_moved_wrong, 0);
    EXPECT_GT(c.n_moved_missed, 0);
    EXPECT_GT(c.n_unmoved_wrong, 0);
    EXPECT_GT(c.n_unmoved_correct, 0);
  }
  EXPECT_EQ(sut.n_dropped(), 0u);
}

TEST_F(PrequentialScorerTest, EachDayEqualsTheOfflineEvaluationOfThatDay) {
  PrequentialScorer sut = make_scorer();
  const std::vector<DayScore> closed = feed_all(sut, true);
  ASSERT_EQ(closed.size(), days_.size());
  for (std::size_t d = 0; d < days_.size(); ++d) {
    SCOPED_TRACE(d);
    const EvaluationResult offline =
        evaluate(predictor_, std::span(days_).subspan(d, 1), dynamic_mask(), {});
    EXPECT_EQ(closed[d].by_lookahead, offline.by_lookahead);
  }
}

TEST_F(PrequentialScorerTest, ModelVersionsSplitADaysCounts) {
  const scene::Day& day = days_.front();
  std::vector<ScoredTick> ticks = ticks_of(day, 0, predictor_, true);
  for (std::size_t s = 10; s < ticks.size(); ++s) ticks[s].model_version = 2;
  PrequentialScorer sut = make_scorer();
  std::vector<DayScore> closed;
  for (ScoredTick& tick : ticks) closed = sut.add(std::move(tick));

  ASSERT_EQ(closed.size(), 2u);
  EXPECT_EQ(closed[0].model_version, 1u);
  EXPECT_EQ(closed[0].n_ticks, 10);
  EXPECT_EQ(closed[1].model_version, 2u);
  EXPECT_EQ(closed[1].n_ticks, static_cast<std::int64_t>(day.samples.size()) - 10);
  // Same predictions, other labels: together they are the one-version day.
  const EvaluationResult offline = evaluate(predictor_, std::span(&day, 1), dynamic_mask(), {});
  EXPECT_EQ(sum_by_lookahead(closed), offline.by_lookahead);
  const std::int64_t n_evaluated = offline.n_evaluated_nodes;
  EXPECT_EQ(closed[0].by_lookahead[0].n_total(), 10 * n_evaluated);
}

TEST_F(PrequentialScorerTest, ADayClosesWithItsLastTick) {
  std::vector<ScoredTick> ticks = ticks_of(days_.front(), 0, predictor_, true);
  PrequentialScorer sut = make_scorer();
  for (std::size_t s = 0; s + 1 < ticks.size(); ++s) {
    EXPECT_TRUE(sut.add(std::move(ticks[s])).empty()) << "closed early at tick " << s;
  }
  EXPECT_FALSE(sut.open_day().pending.empty());
  EXPECT_EQ(sut.add(std::move(ticks.back())).size(), 1u);
  EXPECT_TRUE(sut.open_day().pending.empty());
  EXPECT_TRUE(sut.open_day().scored.empty());
}

TEST_F(PrequentialScorerTest, ADayWithoutItsEndMarkClosesOnTheNextDaysFirstTick) {
  PrequentialScorer marked = make_scorer();
  const std::vector<DayScore> with_end = feed_all(marked, true);
  PrequentialScorer sut = make_scorer();
  const std::vector<DayScore> without_end = feed_all(sut, false);

  ASSERT_EQ(without_end.size(), days_.size() - 1);  // the last day is still open
  for (std::size_t d = 0; d < without_end.size(); ++d) {
    SCOPED_TRACE(d);
    EXPECT_EQ(without_end[d].day.day, with_end[d].day.day);
    EXPECT_EQ(without_end[d].n_ticks, with_end[d].n_ticks);
    EXPECT_EQ(without_end[d].by_lookahead, with_end[d].by_lookahead);
  }
  EXPECT_FALSE(sut.open_day().pending.empty());
}

TEST_F(PrequentialScorerTest, ARestoredOpenDayScoresAsTheUninterruptedOne) {
  const std::vector<ScoredTick> ticks = ticks_of(days_.front(), 0, predictor_, true);
  PrequentialScorer uninterrupted = make_scorer();
  std::vector<DayScore> expected;
  for (const ScoredTick& tick : ticks) expected = uninterrupted.add(tick);

  PrequentialScorer first = make_scorer();
  for (std::size_t s = 0; s < 17; ++s) ASSERT_TRUE(first.add(ticks[s]).empty());
  const OpenDay open = first.open_day();
  EXPECT_EQ(open.pending.size(), static_cast<std::size_t>(kL));
  ASSERT_EQ(open.scored.size(), 1u);
  EXPECT_EQ(open.scored[0].n_ticks, 17 - kL);

  PrequentialScorer sut = make_scorer();
  ASSERT_TRUE(sut.restore(open).ok());
  std::vector<DayScore> closed;
  for (std::size_t s = 17; s < ticks.size(); ++s) closed = sut.add(ticks[s]);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(closed[0].n_ticks, expected[0].n_ticks);
  EXPECT_EQ(closed[0].by_lookahead, expected[0].by_lookahead);
}

TEST_F(PrequentialScorerTest, RestoreRefusesPendingTicksThatAreNotConsecutive) {
  const std::vector<ScoredTick> ticks = ticks_of(days_.front(), 0, predictor_, true);
  OpenDay open;
  open.pending = {ticks[3], ticks[5]};
  PrequentialScorer sut = make_scorer();
  const Status restored = sut.restore(open);
  ASSERT_FALSE(restored.ok());
  EXPECT_NE(restored.error().message.find("tick 5"), std::string::npos) << restored.error().message;
}

TEST_F(PrequentialScorerTest, RestoreRefusesAStoredTickWithTwoMovesOfOneNode) {
  std::vector<ScoredTick> ticks = ticks_of(days_.front(), 0, predictor_, true);
  ticks[2].moves = {{4, 1, 2, 0.9F, 0}, {4, 1, 3, 0.8F, 1}};
  OpenDay open;
  open.pending = {ticks[2]};
  PrequentialScorer sut = make_scorer();
  const Status restored = sut.restore(open);
  ASSERT_FALSE(restored.ok());
  EXPECT_NE(restored.error().message.find("node 4 has two first moves"), std::string::npos)
      << restored.error().message;
}

TEST_F(PrequentialScorerTest, AGapInTheTicksDropsThePendingPredictions) {
  std::vector<ScoredTick> ticks = ticks_of(days_.front(), 0, predictor_, true);
  PrequentialScorer sut = make_scorer();
  std::vector<DayScore> closed;
  for (std::size_t s = 0; s < ticks.size(); ++s) {
    if (s == 20) continue;  // rejected, never scored: ticks 8..19 lack an after-state
    closed = sut.add(std::move(ticks[s]));
  }
  EXPECT_EQ(sut.n_dropped(), static_cast<std::uint64_t>(kL));
  ASSERT_EQ(closed.size(), 1u);
  // Ticks 0..7 complete their window before the gap, 21..29 score up to the day's end.
  EXPECT_EQ(closed[0].n_ticks, 8 + 9);
}

}  // namespace
}  // namespace streak::eval
