// SPDX-License-Identifier: Apache-2.0
// streak-predict's score database (see score_store.hpp).
#include "streak/store/score_store.hpp"

#include <fmt/format.h>

#include "streak/store/service_database.hpp"

namespace streak::store {
namespace {

// A table of day scores: closed days (day_scores) or the open day's so far (open_day_scores).
constexpr const char* kScoreColumns =
    "household TEXT NOT NULL, split INTEGER NOT NULL, day INTEGER NOT NULL, "
    "model_version INTEGER NOT NULL, lookahead INTEGER NOT NULL, session INTEGER NOT NULL, "
    "n_ticks INTEGER NOT NULL, n_moved_correct INTEGER NOT NULL, n_moved_wrong INTEGER NOT NULL, "
    "n_moved_missed INTEGER NOT NULL, n_unmoved_wrong INTEGER NOT NULL, "
    "n_unmoved_correct INTEGER NOT NULL, "
    "PRIMARY KEY(household, split, day, model_version, lookahead)";

const DatabaseKind& score_database() {
  static const std::string schema = fmt::format(R"sql(
CREATE TABLE IF NOT EXISTS schema_info(version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS day_scores({0});
CREATE TABLE IF NOT EXISTS open_day_scores({0});
CREATE TABLE IF NOT EXISTS pending_ticks(
  household TEXT NOT NULL, session INTEGER NOT NULL, split INTEGER NOT NULL,
  day INTEGER NOT NULL, tick INTEGER NOT NULL, time_min REAL NOT NULL,
  model_version INTEGER NOT NULL, state BLOB NOT NULL, moves BLOB, probabilities BLOB,
  PRIMARY KEY(household, split, day, tick));
CREATE TABLE IF NOT EXISTS score_position(
  id INTEGER PRIMARY KEY CHECK (id = 0), next_seq INTEGER NOT NULL);
)sql",
                                                kScoreColumns);
  static const DatabaseKind kind{.name = "score",
                                 .flag = "--scores",
                                 .empty_hint = "delete it",
                                 .schema = schema.c_str(),
                                 .own_table = "day_scores",
                                 .version = 1};
  return kind;
}

// A PredictedMove's integer fields, as stored.
constexpr std::size_t kMoveFields = 4;

std::int64_t split_number(scene::Split split) { return split == scene::Split::kTest ? 1 : 0; }

Result<scene::Split> split_of(const Database& db, std::int64_t number) {
  if (number != 0 && number != 1) {
    return make_error(ErrorCode::kStorage, "{}: split {} is neither 0 (train) nor 1 (test)",
                      db.path(), number);
  }
  return number == 1 ? scene::Split::kTest : scene::Split::kTrain;
}

}  // namespace

Result<std::unique_ptr<ScoreStore>> ScoreStore::open(const std::filesystem::path& path,
                                                     std::int32_t n_nodes) {
  auto db = open_service_database(path, score_database());
  if (!db) return db.error();
  return std::unique_ptr<ScoreStore>(new ScoreStore(std::move(*db), n_nodes));
}

Status ScoreStore::write_scores(const char* table, const eval::DayScore& score) {
  auto remove = db_->prepare(fmt::format(
      "DELETE FROM {} WHERE household = ? AND split = ? AND day = ? AND model_version = ?", table));
  if (!remove) return remove.error();
  remove->bind(1, score.day.household)
      .bind(2, split_number(score.day.split))
      .bind(3, std::int64_t{score.day.day})
      .bind(4, std::int64_t{score.model_version});
  if (auto removed = remove->run(); !removed) return removed;
  auto insert = db_->prepare(
      fmt::format("INSERT INTO {} VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", table));
  if (!insert) return insert.error();
  for (std::size_t k = 0; k < score.by_lookahead.size(); ++k) {
    const eval::OutcomeCounts& c = score.by_lookahead[k];
    insert->reset();
    insert->bind(1, score.day.household)
        .bind(2, split_number(score.day.split))
        .bind(3, std::int64_t{score.day.day})
        .bind(4, std::int64_t{score.model_version})
        .bind(5, static_cast<std::int64_t>(k))
        .bind(6, std::int64_t{score.day.session})
        .bind(7, score.n_ticks)
        .bind(8, c.n_moved_correct)
        .bind(9, c.n_moved_wrong)
        .bind(10, c.n_moved_missed)
        .bind(11, c.n_unmoved_wrong)
        .bind(12, c.n_unmoved_correct);
    if (auto inserted = insert->run(); !inserted) return inserted;
  }
  return ok_status();
}

Status ScoreStore::write_pending(const eval::ScoredTick& tick) {
  const std::vector<std::int16_t> state(tick.state.begin(), tick.state.end());
  std::vector<std::int32_t> moves;
  std::vector<float> probabilities;
  for (const eval::PredictedMove& move : tick.moves) {
    moves.insert(moves.end(), {move.node, move.from, move.to, move.step});
    probabilities.push_back(move.probability);
  }
  auto insert = db_->prepare("INSERT INTO pending_ticks VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!insert) return insert.error();
  return insert->bind(1, tick.day.household)
      .bind(2, std::int64_t{tick.day.session})
      .bind(3, split_number(tick.day.split))
      .bind(4, std::int64_t{tick.day.day})
      .bind(5, std::int64_t{tick.tick})
      .bind(6, tick.time_min)
      .bind(7, std::int64_t{tick.model_version})
      .bind_blob(8, as_bytes_of(state))
      .bind_blob(9, as_bytes_of(moves))
      .bind_blob(10, as_bytes_of(probabilities))
      .run();
}

Status ScoreStore::commit(std::span<const eval::DayScore> closed, const eval::OpenDay& open,
                          std::uint64_t next_seq) {
  auto transaction = Transaction::begin(*db_);
  if (!transaction) return transaction.error();
  for (const eval::DayScore& score : closed) {
    if (auto written = write_scores("day_scores", score); !written) return written;
  }
  if (auto cleared = db_->exec("DELETE FROM open_day_scores; DELETE FROM pending_ticks;");
      !cleared) {
    return cleared;
  }
  for (const eval::DayScore& score : open.scored) {
    if (auto written = write_scores("open_day_scores", score); !written) return written;
  }
  for (const eval::ScoredTick& tick : open.pending) {
    if (auto written = write_pending(tick); !written) return written;
  }
  auto position = db_->prepare(
      "INSERT INTO score_position(id, next_seq) VALUES (0, ?) "
      "ON CONFLICT(id) DO UPDATE SET next_seq = excluded.next_seq");
  if (!position) return position.error();
  if (auto set = position->bind(1, static_cast<std::int64_t>(next_seq)).run(); !set) return set;
  return transaction->commit();
}

Result<std::vector<eval::DayScore>> ScoreStore::read_scores(const char* table) const {
  auto select = db_->prepare(fmt::format(
      "SELECT household, split, day, model_version, lookahead, session, n_ticks, "
      "n_moved_correct, n_moved_wrong, n_moved_missed, n_unmoved_wrong, n_unmoved_correct "
      "FROM {} ORDER BY household, split, day, model_version, lookahead",
      table));
  if (!select) return select.error();
  std::vector<eval::DayScore> scores;
  while (true) {
    auto row = select->step();
    if (!row) return row.error();
    if (!*row) break;
    auto split = split_of(*db_, select->column_int(1));
    if (!split) return split.error();
    eval::DayScore key;
    key.day = {select->column_text(0), static_cast<std::int32_t>(select->column_int(5)), *split,
               static_cast<std::int32_t>(select->column_int(2))};
    key.model_version = static_cast<std::uint32_t>(select->column_int(3));
    const std::int64_t lookahead = select->column_int(4);
    if (lookahead == 0) {
      key.n_ticks = select->column_int(6);
      scores.push_back(std::move(key));
    } else if (scores.empty() || !scores.back().day.same_day(key.day) ||
               scores.back().model_version != key.model_version ||
               static_cast<std::int64_t>(scores.back().by_lookahead.size()) != lookahead) {
      return make_error(ErrorCode::kStorage,
                        "{}: {} of {} day {} model v{} has lookahead {} without the ones before",
                        db_->path(), table, key.day.household, key.day.day, key.model_version,
                        lookahead);
    }
    scores.back().by_lookahead.push_back({select->column_int(7), select->column_int(8),
                                          select->column_int(9), select->column_int(10),
                                          select->column_int(11)});
  }
  return scores;
}

Result<std::vector<eval::DayScore>> ScoreStore::day_scores() const {
  return read_scores("day_scores");
}

Result<eval::OpenDay> ScoreStore::open_day() const {
  eval::OpenDay open;
  auto scored = read_scores("open_day_scores");
  if (!scored) return scored.error();
  open.scored = std::move(*scored);
  auto select = db_->prepare(
      "SELECT household, session, split, day, tick, time_min, model_version, state, moves, "
      "probabilities FROM pending_ticks ORDER BY tick");
  if (!select) return select.error();
  while (true) {
    auto row = select->step();
    if (!row) return row.error();
    if (!*row) break;
    auto split = split_of(*db_, select->column_int(2));
    if (!split) return split.error();
    eval::ScoredTick tick;
    tick.day = {select->column_text(0), static_cast<std::int32_t>(select->column_int(1)), *split,
                static_cast<std::int32_t>(select->column_int(3))};
    tick.tick = static_cast<std::uint32_t>(select->column_int(4));
    tick.time_min = select->column_double(5);
    tick.model_version = static_cast<std::uint32_t>(select->column_int(6));
    const auto state = values_of<std::int16_t>(select->column_blob(7));
    const auto moves = values_of<std::int32_t>(select->column_blob(8));
    const auto probabilities = values_of<float>(select->column_blob(9));
    const std::string place = fmt::format("{}: pending {} day {} tick {}", db_->path(),
                                          tick.day.household, tick.day.day, tick.tick);
    if (state.size() != static_cast<std::size_t>(n_nodes_)) {
      return make_error(ErrorCode::kStorage, "{}: state has {} entries, expected N = {}", place,
                        state.size(), n_nodes_);
    }
    if (moves.size() != kMoveFields * probabilities.size()) {
      return make_error(ErrorCode::kStorage, "{}: {} move fields for {} probabilities", place,
                        moves.size(), probabilities.size());
    }
    tick.state.assign(state.begin(), state.end());
    for (std::size_t m = 0; m < probabilities.size(); ++m) {
      const std::int32_t* move = &moves[kMoveFields * m];
      tick.moves.push_back({move[0], move[1], move[2], probabilities[m], move[3]});
    }
    open.pending.push_back(std::move(tick));
  }
  return open;
}

Result<std::uint64_t> ScoreStore::next_seq() const {
  auto select = db_->prepare("SELECT next_seq FROM score_position WHERE id = 0");
  if (!select) return select.error();
  auto row = select->step();
  if (!row) return row.error();
  if (!*row) return std::uint64_t{1};
  return static_cast<std::uint64_t>(select->column_int(0));
}

}  // namespace streak::store
