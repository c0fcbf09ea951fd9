// SPDX-License-Identifier: Apache-2.0
// The buffer service's SQLite schema and queries (see buffer_store.hpp).
#include "streak/store/buffer_store.hpp"

#include <array>

#include "streak/store/service_database.hpp"

namespace streak::store {
namespace {

constexpr std::int64_t kSchemaVersion = 1;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS schema_info(version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS sessions(
  session INTEGER PRIMARY KEY, household TEXT NOT NULL, n_train_expected INTEGER,
  state TEXT NOT NULL DEFAULT 'receiving');
CREATE TABLE IF NOT EXISTS samples(
  session INTEGER NOT NULL, split INTEGER NOT NULL, day INTEGER NOT NULL, idx INTEGER NOT NULL,
  time_min REAL NOT NULL, before BLOB NOT NULL, after BLOB NOT NULL,
  PRIMARY KEY(session, split, day, idx));
CREATE TABLE IF NOT EXISTS features(
  model_session INTEGER NOT NULL, session INTEGER NOT NULL, day INTEGER NOT NULL,
  idx INTEGER NOT NULL, feature BLOB NOT NULL, PRIMARY KEY(model_session, session, day, idx));
CREATE TABLE IF NOT EXISTS memory(
  session INTEGER NOT NULL, day INTEGER NOT NULL, idx INTEGER NOT NULL, weight REAL NOT NULL,
  rank INTEGER NOT NULL, after_session INTEGER NOT NULL, PRIMARY KEY(session, day, idx));
CREATE TABLE IF NOT EXISTS memory_sessions(session INTEGER PRIMARY KEY, n_source INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS stream_position(
  id INTEGER PRIMARY KEY CHECK (id = 0), next_seq INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS memory_log(
  after_session INTEGER NOT NULL, session INTEGER NOT NULL, n_kept INTEGER NOT NULL,
  n_source INTEGER NOT NULL, PRIMARY KEY(after_session, session));
)sql";

constexpr DatabaseKind kBufferDatabase{.name = "buffer",
                                       .flag = "--db",
                                       .empty_hint = "pass --create",
                                       .schema = kSchema,
                                       .own_table = "samples",
                                       .version = kSchemaVersion};

constexpr std::array<const char*, 4> kStateNames = {"receiving", "complete", "set_published",
                                                    "curated"};

SessionState parse_state(const std::string& text) {
  for (std::size_t i = 0; i < kStateNames.size(); ++i) {
    if (text == kStateNames[i]) return static_cast<SessionState>(i);
  }
  return SessionState::kReceiving;
}

std::vector<std::int16_t> to_blob_values(const scene::ParentVector& parent) {
  return std::vector<std::int16_t>(parent.begin(), parent.end());
}

}  // namespace

const char* session_state_name(SessionState state) {
  return kStateNames[static_cast<std::size_t>(state)];
}

Result<std::unique_ptr<BufferStore>> BufferStore::open(const std::filesystem::path& path,
                                                       std::int32_t n_nodes,
                                                       bool initialise_empty_file) {
  auto db = open_service_database(path, kBufferDatabase, initialise_empty_file);
  if (!db) return db.error();
  return std::unique_ptr<BufferStore>(new BufferStore(std::move(*db), n_nodes));
}

Status BufferStore::upsert_session(std::int32_t session, const std::string& household) {
  auto statement = db_->prepare(
      "INSERT INTO sessions(session, household) VALUES (?, ?) ON CONFLICT(session) DO NOTHING");
  if (!statement) return statement.error();
  return statement->bind(1, std::int64_t{session}).bind(2, household).run();
}

Status BufferStore::set_expected(std::int32_t session, std::int64_t n_train) {
  auto statement = db_->prepare("UPDATE sessions SET n_train_expected = ? WHERE session = ?");
  if (!statement) return statement.error();
  return statement->bind(1, n_train).bind(2, std::int64_t{session}).run();
}

Status BufferStore::set_state(std::int32_t session, SessionState state) {
  auto statement = db_->prepare("UPDATE sessions SET state = ? WHERE session = ?");
  if (!statement) return statement.error();
  return statement->bind(1, std::string(session_state_name(state)))
      .bind(2, std::int64_t{session})
      .run();
}

Result<std::vector<SessionRecord>> BufferStore::sessions() const {
  auto statement = db_->prepare(
      "SELECT session, household, n_train_expected, state FROM sessions ORDER BY session");
  if (!statement) return statement.error();
  std::vector<SessionRecord> records;
  while (true) {
    auto row = statement->step();
    if (!row) return row.error();
    if (!*row) break;
    SessionRecord record;
    record.session = static_cast<std::int32_t>(statement->column_int(0));
    record.household = statement->column_text(1);
    if (!statement->column_is_null(2)) record.n_train_expected = statement->column_int(2);
    record.state = parse_state(statement->column_text(3));
    records.push_back(std::move(record));
  }
  return records;
}

Result<std::optional<std::string>> BufferStore::household_of(std::int32_t session) const {
  auto statement = db_->prepare("SELECT household FROM sessions WHERE session = ?");
  if (!statement) return statement.error();
  statement->bind(1, std::int64_t{session});
  auto row = statement->step();
  if (!row) return row.error();
  if (!*row) return std::optional<std::string>();
  return std::optional<std::string>(statement->column_text(0));
}

Result<std::uint64_t> BufferStore::stream_next_seq() const {
  auto statement = db_->prepare("SELECT next_seq FROM stream_position WHERE id = 0");
  if (!statement) return statement.error();
  auto row = statement->step();
  if (!row) return row.error();
  if (!*row) return std::uint64_t{1};
  return static_cast<std::uint64_t>(statement->column_int(0));
}

Status BufferStore::set_stream_next_seq(std::uint64_t next_seq) {
  auto statement = db_->prepare(
      "INSERT INTO stream_position(id, next_seq) VALUES (0, ?) "
      "ON CONFLICT(id) DO UPDATE SET next_seq = excluded.next_seq");
  if (!statement) return statement.error();
  return statement->bind(1, static_cast<std::int64_t>(next_seq)).run();
}

Result<bool> BufferStore::insert_sample(const StoredSample& sample) {
  auto statement = db_->prepare(
      "INSERT INTO samples(session, split, day, idx, time_min, before, after) "
      "VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT(session, split, day, idx) DO NOTHING");
  if (!statement) return statement.error();
  const auto before = to_blob_values(sample.sample.before);
  const auto after = to_blob_values(sample.sample.after);
  statement->bind(1, std::int64_t{sample.key.session})
      .bind(2, std::int64_t{sample.split == scene::Split::kTrain ? 0 : 1})
      .bind(3, std::int64_t{sample.key.day})
      .bind(4, std::int64_t{sample.key.index})
      .bind(5, sample.sample.time_min)
      .bind_blob(6, as_bytes_of(before))
      .bind_blob(7, as_bytes_of(after));
  if (auto done = statement->run(); !done) return done.error();
  return db_->changes() > 0;
}

Result<std::int64_t> BufferStore::count_samples(std::int32_t session, scene::Split split) const {
  auto statement = db_->prepare("SELECT COUNT(*) FROM samples WHERE session = ? AND split = ?");
  if (!statement) return statement.error();
  statement->bind(1, std::int64_t{session})
      .bind(2, std::int64_t{split == scene::Split::kTrain ? 0 : 1});
  auto row = statement->step();
  if (!row) return row.error();
  return statement->column_int(0);
}

Result<scene::ParentVector> BufferStore::parents_of(const std::vector<std::byte>& blob) const {
  const auto values = values_of<std::int16_t>(blob);
  if (values.size() != static_cast<std::size_t>(n_nodes_)) {
    return make_error(ErrorCode::kStorage, "{}: stored parent vector has {} entries, expected {}",
                      db_->path(), values.size(), n_nodes_);
  }
  return scene::ParentVector(values.begin(), values.end());
}

Result<std::vector<StoredSample>> BufferStore::load_samples(std::int32_t session,
                                                            scene::Split split) const {
  auto statement = db_->prepare(
      "SELECT day, idx, time_min, before, after FROM samples WHERE session = ? AND split = ? "
      "ORDER BY day, idx");
  if (!statement) return statement.error();
  statement->bind(1, std::int64_t{session})
      .bind(2, std::int64_t{split == scene::Split::kTrain ? 0 : 1});
  std::vector<StoredSample> samples;
  while (true) {
    auto row = statement->step();
    if (!row) return row.error();
    if (!*row) break;
    StoredSample stored;
    stored.key = {session, static_cast<std::int32_t>(statement->column_int(0)),
                  static_cast<std::int32_t>(statement->column_int(1))};
    stored.split = split;
    stored.sample.time_min = statement->column_double(2);
    auto before = parents_of(statement->column_blob(3));
    if (!before) return before.error();
    auto after = parents_of(statement->column_blob(4));
    if (!after) return after.error();
    stored.sample.before = std::move(*before);
    stored.sample.after = std::move(*after);
    samples.push_back(std::move(stored));
  }
  return samples;
}

Status BufferStore::insert_feature(std::int32_t model_session, const learn::SampleKey& key,
                                   const std::vector<float>& feature) {
  auto statement = db_->prepare(
      "INSERT OR REPLACE INTO features(model_session, session, day, idx, feature) "
      "VALUES (?, ?, ?, ?, ?)");
  if (!statement) return statement.error();
  return statement->bind(1, std::int64_t{model_session})
      .bind(2, std::int64_t{key.session})
      .bind(3, std::int64_t{key.day})
      .bind(4, std::int64_t{key.index})
      .bind_blob(5, as_bytes_of(feature))
      .run();
}

Result<std::int64_t> BufferStore::count_features(std::int32_t model_session) const {
  auto statement = db_->prepare("SELECT COUNT(*) FROM features WHERE model_session = ?");
  if (!statement) return statement.error();
  statement->bind(1, std::int64_t{model_session});
  auto row = statement->step();
  if (!row) return row.error();
  return statement->column_int(0);
}

Result<Eigen::MatrixXf> BufferStore::load_features(
    std::int32_t model_session, const std::vector<learn::SampleKey>& keys) const {
  auto statement = db_->prepare(
      "SELECT feature FROM features WHERE model_session = ? AND session = ? AND day = ? AND "
      "idx = ?");
  if (!statement) return statement.error();
  Eigen::MatrixXf features;
  for (std::size_t column = 0; column < keys.size(); ++column) {
    const auto& key = keys[column];
    statement->bind(1, std::int64_t{model_session})
        .bind(2, std::int64_t{key.session})
        .bind(3, std::int64_t{key.day})
        .bind(4, std::int64_t{key.index});
    auto row = statement->step();
    if (!row) return row.error();
    if (!*row) {
      return make_error(ErrorCode::kState, "{}: no feature of sample ({}, {}, {}) under model {}",
                        db_->path(), key.session, key.day, key.index, model_session);
    }
    const auto values = values_of<float>(statement->column_blob(0));
    if (features.size() == 0)
      features.resize(static_cast<Eigen::Index>(values.size()),
                      static_cast<Eigen::Index>(keys.size()));
    if (static_cast<Eigen::Index>(values.size()) != features.rows()) {
      return make_error(ErrorCode::kStorage, "{}: feature of length {}, expected {}", db_->path(),
                        values.size(), features.rows());
    }
    features.col(static_cast<Eigen::Index>(column)) =
        Eigen::Map<const Eigen::VectorXf>(values.data(), features.rows());
    statement->reset();
  }
  return features;
}

Result<std::vector<learn::MemorySession>> BufferStore::list_sessions() const {
  auto statement = db_->prepare("SELECT session, n_source FROM memory_sessions ORDER BY session");
  if (!statement) return statement.error();
  std::vector<learn::MemorySession> sessions;
  while (true) {
    auto row = statement->step();
    if (!row) return row.error();
    if (!*row) break;
    sessions.push_back(
        {static_cast<std::int32_t>(statement->column_int(0)), statement->column_int(1)});
  }
  return sessions;
}

Result<std::vector<learn::MemorySample>> BufferStore::load_session(std::int32_t session) const {
  auto held = db_->prepare("SELECT 1 FROM memory_sessions WHERE session = ?");
  if (!held) return held.error();
  held->bind(1, std::int64_t{session});
  auto found = held->step();
  if (!found) return found.error();
  if (!*found) {
    return make_error(ErrorCode::kState, "{}: session {} is not in the memory", db_->path(),
                      session);
  }
  auto statement = db_->prepare(
      "SELECT m.day, m.idx, m.weight, m.rank, s.time_min, s.before, s.after FROM memory m "
      "JOIN samples s ON s.session = m.session AND s.split = 0 AND s.day = m.day AND "
      "s.idx = m.idx WHERE m.session = ? ORDER BY m.day, m.idx");
  if (!statement) return statement.error();
  statement->bind(1, std::int64_t{session});
  std::vector<learn::MemorySample> samples;
  while (true) {
    auto row = statement->step();
    if (!row) return row.error();
    if (!*row) break;
    learn::MemorySample kept;
    kept.key = {session, static_cast<std::int32_t>(statement->column_int(0)),
                static_cast<std::int32_t>(statement->column_int(1))};
    kept.weight = statement->column_double(2);
    kept.rank = static_cast<std::int32_t>(statement->column_int(3));
    kept.sample.time_min = statement->column_double(4);
    auto before = parents_of(statement->column_blob(5));
    if (!before) return before.error();
    auto after = parents_of(statement->column_blob(6));
    if (!after) return after.error();
    kept.sample.before = std::move(*before);
    kept.sample.after = std::move(*after);
    samples.push_back(std::move(kept));
  }
  return samples;
}

Status BufferStore::replace_session(const learn::MemorySession& info,
                                    std::vector<learn::MemorySample> samples) {
  for (const auto& kept : samples) {
    if (kept.key.session != info.session) {
      return make_error(ErrorCode::kValidation, "memory sample of session {} filed under {}",
                        kept.key.session, info.session);
    }
  }
  auto erase = db_->prepare("DELETE FROM memory WHERE session = ?");
  if (!erase) return erase.error();
  if (auto done = erase->bind(1, std::int64_t{info.session}).run(); !done) return done;
  auto session =
      db_->prepare("INSERT OR REPLACE INTO memory_sessions(session, n_source) VALUES (?, ?)");
  if (!session) return session.error();
  if (auto done = session->bind(1, std::int64_t{info.session}).bind(2, info.n_source).run();
      !done) {
    return done;
  }
  auto insert = db_->prepare(
      "INSERT INTO memory(session, day, idx, weight, rank, after_session) VALUES (?, ?, ?, ?, ?, "
      "?)");
  if (!insert) return insert.error();
  for (const auto& kept : samples) {
    insert->bind(1, std::int64_t{kept.key.session})
        .bind(2, std::int64_t{kept.key.day})
        .bind(3, std::int64_t{kept.key.index})
        .bind(4, kept.weight)
        .bind(5, std::int64_t{kept.rank})
        .bind(6, std::int64_t{rebuild_session_});
    if (auto done = insert->run(); !done) return done;
  }
  auto log = db_->prepare(
      "INSERT OR REPLACE INTO memory_log(after_session, session, n_kept, n_source) "
      "VALUES (?, ?, ?, ?)");
  if (!log) return log.error();
  return log->bind(1, std::int64_t{rebuild_session_})
      .bind(2, std::int64_t{info.session})
      .bind(3, static_cast<std::int64_t>(samples.size()))
      .bind(4, info.n_source)
      .run();
}

Status BufferStore::clear() {
  return db_->exec("DELETE FROM memory; DELETE FROM memory_sessions;");
}

Result<std::vector<MemoryLogRow>> BufferStore::memory_log() const {
  auto statement =
      db_->prepare("SELECT after_session, session, n_kept, n_source FROM memory_log ORDER BY 1, 2");
  if (!statement) return statement.error();
  std::vector<MemoryLogRow> rows;
  while (true) {
    auto row = statement->step();
    if (!row) return row.error();
    if (!*row) break;
    rows.push_back({static_cast<std::int32_t>(statement->column_int(0)),
                    static_cast<std::int32_t>(statement->column_int(1)), statement->column_int(2),
                    statement->column_int(3)});
  }
  return rows;
}

}  // namespace streak::store
