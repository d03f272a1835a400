#pragma once
// Schema migrations, tracked by PRAGMA user_version: migration i (1-based) brings a database from
// version i - 1 to i. Applied in order at start-up, each in its own transaction; a database newer
// than this build is refused.
#include "storage/sqlite.hpp"

namespace mimic::storage {

int latest_schema_version();
// Returns the version the database is at afterwards. Throws SqliteError on a newer database.
int migrate(Database& db);

}  // namespace mimic::storage
