// SPDX-License-Identifier: Apache-2.0
// Opening a service's SQLite database (see service_database.hpp).
#include "streak/store/service_database.hpp"

namespace streak::store {
namespace {

// quick_check and the schema table, on a file that held something before it was opened.
Status check_existing(Database& db, const DatabaseKind& kind) {
  auto check = db.prepare("PRAGMA quick_check");
  if (!check) return check.error();
  auto row = check->step();
  if (!row) return row.error();
  if (!*row || check->column_text(0) != "ok") {
    return make_error(ErrorCode::kStorage,
                      "{}: the database is damaged (PRAGMA quick_check: {}); restore it from a "
                      "copy, the service does not run on it",
                      db.path(), *row ? check->column_text(0) : std::string("no answer"));
  }
  for (const char* table : {"schema_info", kind.own_table}) {
    auto schema =
        db.prepare("SELECT COUNT(*) FROM sqlite_schema WHERE type = 'table' AND name = ?");
    if (!schema) return schema.error();
    auto counted = schema->bind(1, std::string(table)).step();
    if (!counted) return counted.error();
    if (schema->column_int(0) == 0) {
      return make_error(ErrorCode::kStorage,
                        "{}: an SQLite database, but not a {} database (no {} table); give {} a "
                        "path of its own",
                        db.path(), kind.name, table, kind.flag);
    }
  }
  return ok_status();
}

Status create_schema(Database& db, const DatabaseKind& kind) {
  if (auto made = db.exec(kind.schema); !made) return made;
  auto version = db.prepare("SELECT version FROM schema_info");
  if (!version) return version.error();
  auto row = version->step();
  if (!row) return row.error();
  if (!*row) {
    auto insert = db.prepare("INSERT INTO schema_info(version) VALUES (?)");
    if (!insert) return insert.error();
    return insert->bind(1, kind.version).run();
  }
  if (version->column_int(0) != kind.version) {
    return make_error(ErrorCode::kStorage, "{}: schema version {}, this build reads {}", db.path(),
                      version->column_int(0), kind.version);
  }
  return ok_status();
}

}  // namespace

Result<std::unique_ptr<Database>> open_service_database(const std::filesystem::path& path,
                                                        const DatabaseKind& kind,
                                                        bool initialise_empty_file) {
  std::error_code ec;
  const std::filesystem::file_status file = std::filesystem::status(path, ec);
  const bool exists = std::filesystem::exists(file);
  if (exists && !std::filesystem::is_regular_file(file)) {
    return make_error(ErrorCode::kStorage, "{}: not a regular file", path.string());
  }
  const bool empty = exists && std::filesystem::file_size(path, ec) == 0 && !ec;
  if (empty && !initialise_empty_file) {
    return make_error(ErrorCode::kStorage,
                      "{}: the file is empty (0 bytes), not a {} database; if it is a truncated "
                      "database restore it, if it is meant to be a new one {}",
                      path.string(), kind.name, kind.empty_hint);
  }
  auto db = Database::open(path);
  if (!db) return db.error();
  if (exists && !empty) {
    if (auto sound = check_existing(**db, kind); !sound) return sound.error();
  }
  if (auto created = create_schema(**db, kind); !created) return created.error();
  return std::move(*db);
}

}  // namespace streak::store
