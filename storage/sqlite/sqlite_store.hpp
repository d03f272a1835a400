#pragma once
// The SQLite backend of SkillStore (the default): one database file in WAL mode (readers never
// wait for the writer), a small pool of connections so HTTP threads and job workers do not share
// one. The store is SqlStore's; SQLite's dialect is in storage/sqlite/sqlite_store.cpp.
#include <string>

#include "storage/sql/sql_store.hpp"
#include "storage/sqlite/sqlite.hpp"

namespace mimic::storage {

class SqliteStore final : public SqlStore {
 public:
  // Opens (creating if needed) and migrates the database.
  explicit SqliteStore(const std::string& path, int connections = 8);
  // PRAGMA integrity_check: "ok" when the file is sound.
  std::string integrity_check();
};

// The schema version a database this build creates is at (PRAGMA user_version).
int latest_schema_version();

}  // namespace mimic::storage
