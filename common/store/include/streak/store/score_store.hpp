// SPDX-License-Identifier: Apache-2.0
// ScoreStore: streak-predict's online scores in one SQLite file (--scores): every closed day's
// counts per model version and lookahead, and what a restart needs to go on with the open day
// (its counts so far, its predictions still waiting for truth, the state stream scored so far),
// all written in one transaction per tick, so a restart neither loses nor doubles a count.
//
// Schema (version 1):
//   day_scores(household, split 0 train / 1 test, day, model_version, lookahead, session,
//              n_ticks, n_moved_correct, n_moved_wrong, n_moved_missed, n_unmoved_wrong,
//              n_unmoved_correct)   PK (household, split, day, model_version, lookahead)
//   open_day_scores(the same)       the open day's counts so far
//   pending_ticks(household, session, split, day, tick, time_min, model_version,
//                 state BLOB int16 x N, moves BLOB int32 x 4 (node, from, to, step) per move,
//                 probabilities BLOB float32 per move)   PK (household, split, day, tick)
//   score_position(next_seq)        every state seq below it is scored
//   Moved Correct at 10 min per day: sqlite3 scores.db "SELECT household, day, model_version,
//     100.0 * n_moved_correct / (n_moved_correct + n_moved_wrong + n_moved_missed)
//     FROM day_scores WHERE lookahead = 0"
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "streak/eval/prequential_scorer.hpp"
#include "streak/store/sqlite.hpp"

namespace streak::store {

class ScoreStore {
 public:
  // Opens (creating) the database as open_service_database does (kStorage for a file that is
  // not a sound score database). n_nodes: N, the length of every stored state.
  static Result<std::unique_ptr<ScoreStore>> open(const std::filesystem::path& path,
                                                  std::int32_t n_nodes);

  // In one transaction: stores the closed days' scores (a day and version stored before is
  // replaced, not added to), replaces the open day with `open`, and records that every state
  // seq below next_seq is scored.
  Status commit(std::span<const eval::DayScore> closed, const eval::OpenDay& open,
                std::uint64_t next_seq);

  // The closed days' scores, by household, split, day and model version.
  Result<std::vector<eval::DayScore>> day_scores() const;
  // The open day as last committed (empty in a new database). kStorage for a stored state of
  // another length than N, or move blobs that do not pair up.
  Result<eval::OpenDay> open_day() const;
  // 1 in a new database.
  Result<std::uint64_t> next_seq() const;

 private:
  ScoreStore(std::unique_ptr<Database> db, std::int32_t n_nodes)
      : db_(std::move(db)), n_nodes_(n_nodes) {}
  Status write_scores(const char* table, const eval::DayScore& score);
  Status write_pending(const eval::ScoredTick& tick);
  Result<std::vector<eval::DayScore>> read_scores(const char* table) const;

  std::unique_ptr<Database> db_;
  std::int32_t n_nodes_;
};

}  // namespace streak::store
