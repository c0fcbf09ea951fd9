// SPDX-License-Identifier: Apache-2.0
// SQLite RAII wrapper (see sqlite.hpp).
#include "streak/store/sqlite.hpp"

#include <sqlite3.h>

namespace streak::store {
namespace {

Error sqlite_error(const std::string& path, sqlite3* db, const std::string& what) {
  return make_error(ErrorCode::kStorage, "{}: {}: {}", path, what,
                    db != nullptr ? sqlite3_errmsg(db) : "out of memory");
}

}  // namespace

Statement::Statement(Statement&& other) noexcept
    : statement_(other.statement_), path_(other.path_), bind_error_(other.bind_error_) {
  other.statement_ = nullptr;
}

Statement::~Statement() {
  if (statement_ != nullptr) sqlite3_finalize(statement_);
}

Statement& Statement::bind(int index, std::int64_t value) {
  if (const int rc = sqlite3_bind_int64(statement_, index, value); rc != SQLITE_OK)
    bind_error_ = rc;
  return *this;
}

Statement& Statement::bind(int index, double value) {
  if (const int rc = sqlite3_bind_double(statement_, index, value); rc != SQLITE_OK)
    bind_error_ = rc;
  return *this;
}

Statement& Statement::bind(int index, const std::string& value) {
  const int rc = sqlite3_bind_text(statement_, index, value.c_str(), static_cast<int>(value.size()),
                                   SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) bind_error_ = rc;
  return *this;
}

Statement& Statement::bind_blob(int index, std::span<const std::byte> bytes) {
  const int rc = sqlite3_bind_blob(statement_, index, bytes.data(), static_cast<int>(bytes.size()),
                                   SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) bind_error_ = rc;
  return *this;
}

Result<bool> Statement::step() {
  if (bind_error_ != 0) {
    return make_error(ErrorCode::kStorage, "{}: bind failed: {}", *path_,
                      sqlite3_errstr(bind_error_));
  }
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return sqlite_error(*path_, sqlite3_db_handle(statement_), sqlite3_sql(statement_));
}

Status Statement::run() {
  while (true) {
    auto row = step();
    if (!row) return row.error();
    if (!*row) break;
  }
  reset();
  return ok_status();
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
  bind_error_ = 0;
}

bool Statement::column_is_null(int index) const {
  return sqlite3_column_type(statement_, index) == SQLITE_NULL;
}

std::int64_t Statement::column_int(int index) const {
  return sqlite3_column_int64(statement_, index);
}

double Statement::column_double(int index) const {
  return sqlite3_column_double(statement_, index);
}

std::string Statement::column_text(int index) const {
  const auto* text = sqlite3_column_text(statement_, index);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}

std::vector<std::byte> Statement::column_blob(int index) const {
  const auto* data = static_cast<const std::byte*>(sqlite3_column_blob(statement_, index));
  const int size = sqlite3_column_bytes(statement_, index);
  return data != nullptr ? std::vector<std::byte>(data, data + size) : std::vector<std::byte>();
}

Result<std::unique_ptr<Database>> Database::open(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) {
    Error error = sqlite_error(path.string(), db, "cannot open");
    sqlite3_close(db);
    return error;
  }
  std::unique_ptr<Database> self(new Database(db, path.string()));
  sqlite3_busy_timeout(db, 5000);
  for (const char* pragma : {"PRAGMA page_size = 16384", "PRAGMA journal_mode = WAL",
                             "PRAGMA synchronous = NORMAL", "PRAGMA foreign_keys = ON"}) {
    if (auto done = self->exec(pragma); !done) return done.error();
  }
  return self;
}

Database::~Database() { sqlite3_close(db_); }

std::int64_t Database::changes() const { return sqlite3_changes64(db_); }

Status Database::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    Error error = make_error(ErrorCode::kStorage, "{}: {}: {}", path_, sql,
                             message != nullptr ? message : "unknown error");
    sqlite3_free(message);
    return error;
  }
  return ok_status();
}

Result<Statement> Database::prepare(const std::string& sql) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &statement, nullptr) !=
      SQLITE_OK) {
    return sqlite_error(path_, db_, "prepare " + sql);
  }
  return Statement(statement, &path_);
}

Result<Transaction> Transaction::begin(Database& db) {
  if (auto begun = db.exec("BEGIN IMMEDIATE"); !begun) return begun.error();
  return Transaction(db);
}

Transaction::~Transaction() {
  if (open_) (void)db_->exec("ROLLBACK");
}

Status Transaction::commit() {
  if (auto done = db_->exec("COMMIT"); !done) return done;
  open_ = false;
  return ok_status();
}

}  // namespace streak::store
