// SPDX-License-Identifier: Apache-2.0
// Online scoring of tick predictions (see prequential_scorer.hpp). Each pending prediction keeps,
// per evaluated node, the FirstChanges the offline evaluation keeps for a test step; outcome_at
// turns them into the same counts.
#include "streak/eval/prequential_scorer.hpp"

#include <algorithm>
#include <optional>
#include <span>
#include <string>

#include <fmt/format.h>

#include "streak/core/check.hpp"
#include "streak/eval/predictor.hpp"

namespace streak::eval {

PrequentialScorer::PrequentialScorer(std::vector<scene::NodeIndex> rows, std::int32_t n_nodes,
                                     std::int32_t n_lookahead)
    : rows_(std::move(rows)), n_nodes_(n_nodes), n_lookahead_(n_lookahead) {
  STREAK_CHECK(n_lookahead_ >= 1 && n_lookahead_ <= scene::kMaxLookahead,
               "PrequentialScorer: n_lookahead must be in 1..L");
  STREAK_CHECK(std::is_sorted(rows_.begin(), rows_.end()) &&
                   (rows_.empty() || (rows_.front() >= 0 && rows_.back() < n_nodes_)),
               "PrequentialScorer: rows must be ascending node indices below N");
}

namespace {

// Why the tick cannot be scored, or nullopt.
std::optional<std::string> tick_problem(const ScoredTick& tick,
                                        std::span<const scene::NodeIndex> rows,
                                        std::int32_t n_nodes, std::int32_t n_lookahead) {
  if (static_cast<std::int32_t>(tick.state.size()) != n_nodes) {
    return fmt::format("state has {} entries, expected N = {}", tick.state.size(), n_nodes);
  }
  for (const scene::NodeIndex parent : tick.state) {
    if (parent < scene::kNoParent || parent >= n_nodes) {
      return fmt::format("parent {} outside [-1, {})", parent, n_nodes);
    }
  }
  std::vector<bool> moved(static_cast<std::size_t>(n_nodes), false);
  for (const PredictedMove& move : tick.moves) {
    if (!std::binary_search(rows.begin(), rows.end(), move.node)) {
      return fmt::format("a move of node {}, which is not evaluated", move.node);
    }
    if (moved[static_cast<std::size_t>(move.node)]) {
      return fmt::format("node {} has two first moves", move.node);
    }
    moved[static_cast<std::size_t>(move.node)] = true;
    if (move.to < 0 || move.to >= n_nodes || move.step < 0 || move.step >= n_lookahead) {
      return fmt::format("node {}'s move to {} at step {} is outside N = {} or L = {}", move.node,
                         move.to, move.step, n_nodes, n_lookahead);
    }
  }
  return std::nullopt;
}

}  // namespace

PrequentialScorer::Pending PrequentialScorer::make_pending(ScoredTick tick) const {
  Pending pending;
  pending.changes.assign(
      rows_.size(), FirstChanges{n_lookahead_, -1, n_lookahead_, -1, scene::ChangeType::kNone});
  for (const PredictedMove& move : tick.moves) {
    const auto e = static_cast<std::size_t>(
        std::lower_bound(rows_.begin(), rows_.end(), move.node) - rows_.begin());
    FirstChanges& c = pending.changes[e];
    c.predicted_step = move.step;
    c.predicted_location = move.to;
  }
  pending.tick = std::move(tick);
  return pending;
}

std::vector<DayScore> PrequentialScorer::add(ScoredTick tick) {
  if (auto problem = tick_problem(tick, rows_, n_nodes_, n_lookahead_)) {
    const std::string message =
        fmt::format("{} day {} tick {}: {}", tick.day.household, tick.day.day, tick.tick, *problem);
    STREAK_CHECK(false, message.c_str());  // the predict service validated its states
  }
  std::vector<DayScore> closed;
  if (day_open_ && !tick.day.same_day(day_)) closed = close_day();
  if (day_open_ && tick.tick != last_tick_ + 1) {
    n_dropped_ += pending_.size();
    pending_.clear();
  } else if (day_open_) {
    observe(tick.state);
  }
  day_open_ = true;
  day_ = tick.day;
  last_tick_ = tick.tick;
  if (tick.day_end) {
    closed = close_day();  // the last tick itself has no sample after it
  } else {
    pending_.push_back(make_pending(std::move(tick)));
  }
  return closed;
}

void PrequentialScorer::observe(const scene::ParentVector& state) {
  for (Pending& p : pending_) {
    for (std::size_t e = 0; e < rows_.size(); ++e) {
      FirstChanges& c = p.changes[e];
      const auto row = static_cast<std::size_t>(rows_[e]);
      const scene::NodeIndex now = location_of(state[row]);
      if (c.true_step == n_lookahead_ && now != location_of(p.tick.state[row])) {
        c.true_step = p.n_seen;
        c.true_location = now;
      }
    }
    ++p.n_seen;
  }
  // The oldest prediction's window is complete after L after-states.
  if (!pending_.empty() && pending_.front().n_seen == n_lookahead_) {
    score(pending_.front());
    pending_.erase(pending_.begin());
  }
}

void PrequentialScorer::score(const Pending& pending) {
  DayScore& day = scored_[pending.tick.model_version];
  if (day.by_lookahead.empty()) {
    day.day = pending.tick.day;
    day.model_version = pending.tick.model_version;
    day.by_lookahead.assign(static_cast<std::size_t>(n_lookahead_), OutcomeCounts{});
  }
  ++day.n_ticks;
  for (FirstChanges c : pending.changes) {
    // The evaluation's rollout has only n_seen steps here: a later predicted move never exists.
    if (c.predicted_step >= pending.n_seen) c.predicted_step = n_lookahead_;
    for (std::int32_t k = 0; k < n_lookahead_; ++k) {
      day.by_lookahead[static_cast<std::size_t>(k)] += outcome_at(c, k);
    }
  }
}

std::vector<DayScore> PrequentialScorer::close_day() {
  for (const Pending& p : pending_) {
    if (p.n_seen > 0) score(p);  // n_seen 0: the day's last tick
  }
  pending_.clear();
  std::vector<DayScore> closed;
  for (auto& [version, day] : scored_) closed.push_back(std::move(day));
  scored_.clear();
  day_open_ = false;
  return closed;
}

OpenDay PrequentialScorer::open_day() const {
  OpenDay open;
  for (const auto& [version, day] : scored_) open.scored.push_back(day);
  for (const Pending& p : pending_) open.pending.push_back(p.tick);
  return open;
}

Status PrequentialScorer::restore(OpenDay open) {
  STREAK_CHECK(!day_open_ && scored_.empty(), "PrequentialScorer::restore: the scorer is in use");
  if (open.pending.empty() && !open.scored.empty()) {
    return make_error(ErrorCode::kValidation, "an open day with scores but no pending tick");
  }
  for (ScoredTick& tick : open.pending) {
    const std::string place =
        fmt::format("pending {} day {} tick {}", tick.day.household, tick.day.day, tick.tick);
    if (auto problem = tick_problem(tick, rows_, n_nodes_, n_lookahead_)) {
      return make_error(ErrorCode::kValidation, "{}: {}", place, *problem);
    }
    if (tick.day_end || (day_open_ && (!tick.day.same_day(day_) || tick.tick != last_tick_ + 1))) {
      return make_error(ErrorCode::kValidation,
                        "{}: pending ticks are consecutive ticks of one day, none its last", place);
    }
    add(std::move(tick));
  }
  for (DayScore& day : open.scored) {
    if (!day.day.same_day(day_) ||
        day.by_lookahead.size() != static_cast<std::size_t>(n_lookahead_)) {
      return make_error(ErrorCode::kValidation,
                        "the open day's scores of model v{} are of {} day {} with {} lookaheads; "
                        "its pending ticks are of {} day {}, L = {}",
                        day.model_version, day.day.household, day.day.day, day.by_lookahead.size(),
                        day_.household, day_.day, n_lookahead_);
    }
    const std::uint32_t version = day.model_version;
    scored_.insert_or_assign(version, std::move(day));
  }
  return ok_status();
}

}  // namespace streak::eval
