// SQLite's dialect of the store: every SQL text SqlStore needs that is SQLite's own.
#include "storage/sqlite/sqlite_store.hpp"

#include "storage/sql/migrations.hpp"
#include "storage/sql/sql_store_internal.hpp"

namespace mimic::storage {
namespace {

const SqlDialect kSqlite{
    .types = {.id = "INTEGER PRIMARY KEY AUTOINCREMENT", .integer = "INTEGER", .name = "TEXT"},
    .migrations = {{schema::kLibrary}, {schema::kDefaultAlias}, {schema::kVersionNotes}, {schema::kLeases},
                   {schema::kTokens}, {schema::kArchived}, {schema::kWorkerKills}, {schema::kVersionDistributions},
                   {schema::kJobDemoSets}},
    .version_read = "PRAGMA user_version",
    .version_set = "PRAGMA user_version = ",
    .now = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')",
    .now_plus_seconds = [](int n) {
      return "strftime('%Y-%m-%dT%H:%M:%fZ', 'now', printf('+%.3f seconds', $" + std::to_string(n) + "))";
    },
    // IMMEDIATE: the write lock taken up front, so busy_timeout applies (a deferred transaction
    // that reads first and then writes may fail at once instead). It holds the whole database, so
    // no row is locked on its own; and one server has the data folder, so none shares the database.
    .begin_write = "BEGIN IMMEDIATE",
    .begin_snapshot = "BEGIN",  // deferred: in WAL mode the snapshot of its first read, blocking no writer
    .token_order = "rowid",
    .database_bytes = "SELECT page_count * page_size FROM pragma_page_count(), pragma_page_size()",
};

}  // namespace

SqliteStore::SqliteStore(const std::string& path, int connections)
    : SqlStore(kSqlite, [path] { return std::make_unique<Database>(path); }, connections) {}

std::string SqliteStore::integrity_check() {
  auto c = connection();
  return c->query("PRAGMA integrity_check").text(0, 0);
}

int latest_schema_version() { return static_cast<int>(kSqlite.migrations.size()); }

}  // namespace mimic::storage
