// SPDX-License-Identifier: Apache-2.0
// Opening a service's own SQLite database (the buffer's, the predictor's scores) with the checks
// every one needs before a service runs on it: a missing file is created with the schema; an
// existing one must be a sound database of that kind and schema version, else it is refused and
// left as it is.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "streak/store/sqlite.hpp"

namespace streak::store {

struct DatabaseKind {
  const char* name;        // "buffer": messages say "not a buffer database"
  const char* flag;        // the option naming the file, for the hints ("--db")
  const char* empty_hint;  // what to do with a 0-byte file that is meant to be a new database
  const char* schema;      // CREATE TABLE IF NOT EXISTS ...; includes schema_info(version)
  const char* own_table;   // a table of the schema only this kind has: tells the kinds apart
  std::int64_t version;    // the schema version this build reads and writes
};

// Opens (creating) the database at path. kStorage, naming the file and the reason, for: not a
// regular file; an empty (0-byte) file unless initialise_empty_file (a truncated database and a
// touched new file look the same, and only the user knows which); PRAGMA quick_check failing;
// no schema_info table (a foreign database) or no own_table (another service's database);
// another schema version.
Result<std::unique_ptr<Database>> open_service_database(const std::filesystem::path& path,
                                                        const DatabaseKind& kind,
                                                        bool initialise_empty_file = false);

}  // namespace streak::store
