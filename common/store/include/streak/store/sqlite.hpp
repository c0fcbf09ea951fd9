// SPDX-License-Identifier: Apache-2.0
// A thin RAII layer over SQLite (Debian's libsqlite3): a Database that opens a file in WAL mode,
// Statements with typed binds and columns, and Transactions. Every failure becomes an Error that
// names the database file and SQLite's message; nothing here throws.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "streak/core/result.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace streak::store {

class Statement {
 public:
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;
  ~Statement();

  // Binds (1-based) parameters; chainable. Errors surface at step().
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, const std::string& value);
  Statement& bind_blob(int index, std::span<const std::byte> bytes);

  // One step: true while a row is available, false when done.
  Result<bool> step();
  // Runs to completion (for statements without rows).
  Status run();
  void reset();

  bool column_is_null(int index) const;
  std::int64_t column_int(int index) const;
  double column_double(int index) const;
  std::string column_text(int index) const;
  std::vector<std::byte> column_blob(int index) const;

 private:
  friend class Database;
  Statement(sqlite3_stmt* statement, const std::string* path)
      : statement_(statement), path_(path) {}
  sqlite3_stmt* statement_;
  const std::string* path_;
  int bind_error_ = 0;
};

class Database {
 public:
  // Opens (creating) the file with WAL journaling, NORMAL sync, foreign keys on, 16 KiB pages
  // for a new file (toolchain-notes: faster bulk inserts of blobs).
  static Result<std::unique_ptr<Database>> open(const std::filesystem::path& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  Status exec(const std::string& sql);
  Result<Statement> prepare(const std::string& sql);
  const std::string& path() const { return path_; }
  // Rows changed by the last INSERT/UPDATE/DELETE.
  std::int64_t changes() const;

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_;
  std::string path_;
};

// BEGIN IMMEDIATE ... COMMIT; rolled back unless commit() succeeded.
class Transaction {
 public:
  static Result<Transaction> begin(Database& db);
  Transaction(Transaction&& other) noexcept : db_(other.db_), open_(other.open_) {
    other.open_ = false;
  }
  ~Transaction();
  Status commit();

 private:
  explicit Transaction(Database& db) : db_(&db), open_(true) {}
  Database* db_;
  bool open_;
};

// Vectors as little-endian blobs (the machine's layout: x86-64 and arm64 are both little-endian).
template <class T>
std::span<const std::byte> as_bytes_of(const std::vector<T>& values) {
  return std::as_bytes(std::span<const T>(values));
}
template <class T>
std::vector<T> values_of(const std::vector<std::byte>& bytes) {
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

}  // namespace streak::store
