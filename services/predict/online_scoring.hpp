// SPDX-License-Identifier: Apache-2.0
// OnlineScoring: predict's prequential scores. Every state-tick prediction is scored against the
// ticks that follow it in its day (eval::PrequentialScorer, L = n_steps); a day that closes is
// logged, published as one DayScore per model version that answered it (streak/predict/scores)
// and, with a scores file, stored (store::ScoreStore) with the open day's pending predictions and
// the state seq scored, so a restart continues the day without losing or doubling a count.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "streak/dds/status_reporter.hpp"
#include "streak/dds/writer.hpp"
#include "streak/eval/prequential_scorer.hpp"
#include "streak/scene/types.hpp"
#include "streak/store/score_store.hpp"

namespace streak::services {

class OnlineScoring {
 public:
  // evaluated_rows / n_nodes / n_steps: the scorer's (the model mask's evaluated nodes, N, L).
  OnlineScoring(std::vector<scene::NodeIndex> evaluated_rows, std::int32_t n_nodes,
                std::int32_t n_steps, double dt_min);

  // Opens (or creates) scores_path and continues its open day; nothing to open when empty.
  Status open(const std::string& scores_path, std::int32_t n_nodes);
  // Where DayScores go and what counts them; both must outlive this.
  void connect(dds::Writer<msg::DayScorePubSubType>& day_scores, dds::StatusReporter& status) {
    day_scores_ = &day_scores;
    status_ = &status;
  }

  // Scores the prediction of tick, made on the state of stream seq `seq` (unless scored before a
  // restart); publishes, logs and stores the scores of a day it closes, and stores the open day.
  Status score(std::uint64_t seq, eval::ScoredTick tick);

  // DayScores published (any thread).
  std::uint64_t n_day_scores() const { return n_day_scores_; }

 private:
  Status publish(const eval::DayScore& score);

  double dt_min_;
  eval::PrequentialScorer scorer_;
  std::unique_ptr<store::ScoreStore> store_;  // null without a scores file
  std::uint64_t scored_next_seq_ = 1;         // every state seq below it is scored
  dds::Writer<msg::DayScorePubSubType>* day_scores_ = nullptr;
  dds::StatusReporter* status_ = nullptr;
  std::atomic<std::uint64_t> n_day_scores_{0};
};

}  // namespace streak::services
