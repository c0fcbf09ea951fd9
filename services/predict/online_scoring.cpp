// SPDX-License-Identifier: Apache-2.0
// Predict's prequential scores per day (see online_scoring.hpp).
#include "online_scoring.hpp"

#include <spdlog/spdlog.h>

#include "streak/dds/wire.hpp"

namespace streak::services {

OnlineScoring::OnlineScoring(std::vector<scene::NodeIndex> evaluated_rows, std::int32_t n_nodes,
                             std::int32_t n_steps, double dt_min)
    : dt_min_(dt_min), scorer_(std::move(evaluated_rows), n_nodes, n_steps) {}

Status OnlineScoring::open(const std::string& scores_path, std::int32_t n_nodes) {
  if (scores_path.empty()) return ok_status();
  auto store = store::ScoreStore::open(scores_path, n_nodes);
  if (!store) return store.error();
  store_ = std::move(*store);
  auto next_seq = store_->next_seq();
  if (!next_seq) return next_seq.error();
  scored_next_seq_ = *next_seq;
  auto open = store_->open_day();
  if (!open) return open.error();
  const std::size_t n_pending = open->pending.size();
  if (auto restored = scorer_.restore(std::move(*open)); !restored) {
    return make_error(ErrorCode::kStorage, "{}: the open day: {}", scores_path,
                      restored.error().message);
  }
  if (n_pending > 0) {
    spdlog::info("predict: scores in {}: states scored up to seq {}, {} predictions pending",
                 scores_path, scored_next_seq_ - 1, n_pending);
  }
  return ok_status();
}

Status OnlineScoring::score(std::uint64_t seq, eval::ScoredTick tick) {
  if (seq < scored_next_seq_) return ok_status();  // scored before a restart
  const std::string household = tick.day.household;
  const std::int32_t day = tick.day.day;
  const std::uint32_t tick_index = tick.tick;
  const std::uint64_t n_dropped = scorer_.n_dropped();
  const std::vector<eval::DayScore> closed = scorer_.add(std::move(tick));
  if (scorer_.n_dropped() > n_dropped) {
    spdlog::warn(
        "predict: {} day {} tick {}: {} predictions before it not scored (a tick "
        "between was rejected or lost)",
        household, day, tick_index, scorer_.n_dropped() - n_dropped);
  }
  for (const eval::DayScore& closed_day : closed) {
    if (auto published = publish(closed_day); !published) return published;
  }
  scored_next_seq_ = seq + 1;
  if (!store_) return ok_status();
  return store_->commit(closed, scorer_.open_day(), scored_next_seq_);
}

Status OnlineScoring::publish(const eval::DayScore& score) {
  msg::DayScore message;
  message.household(score.day.household);
  message.session(score.day.session);
  message.split(dds::split_octet(score.day.split));
  message.day(score.day.day);
  message.model_version(score.model_version);
  message.n_ticks(static_cast<std::uint32_t>(score.n_ticks));
  for (const eval::OutcomeCounts& c : score.by_lookahead) {
    msg::OutcomeCounts counts;
    counts.n_moved_correct(static_cast<std::uint64_t>(c.n_moved_correct));
    counts.n_moved_wrong(static_cast<std::uint64_t>(c.n_moved_wrong));
    counts.n_moved_missed(static_cast<std::uint64_t>(c.n_moved_missed));
    counts.n_unmoved_wrong(static_cast<std::uint64_t>(c.n_unmoved_wrong));
    counts.n_unmoved_correct(static_cast<std::uint64_t>(c.n_unmoved_correct));
    message.by_lookahead().push_back(counts);
  }
  if (auto written = day_scores_->write(message); !written) return written;
  status_->count_published();
  ++n_day_scores_;
  const eval::OutcomeCounts& first = score.by_lookahead.front();
  spdlog::info(
      "predict: score {} {} day {} model v{}: {} ticks, Moved Correct {:.1f} % at {:g} min ({} of "
      "{} moves), Unmoved Correct {:.1f} %",
      score.day.household, score.day.split == scene::Split::kTest ? "test" : "train", score.day.day,
      score.model_version, score.n_ticks, first.moved_correct_percent(), dt_min_,
      first.n_moved_correct, first.n_moved(), first.unmoved_correct_percent());
  return ok_status();
}

}  // namespace streak::services
