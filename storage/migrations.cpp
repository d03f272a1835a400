#include "storage/migrations.hpp"

#include <array>
#include <string>

namespace mimic::storage {
namespace {

#define MIMIC_NOW "(strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))"

constexpr std::array kMigrations = {
    // 1: the skill library.
    R"sql(
CREATE TABLE recordings (
  sha256     TEXT PRIMARY KEY,
  size       INTEGER NOT NULL,
  format     TEXT NOT NULL,
  created_at TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(
);
CREATE TABLE demos (
  id               INTEGER PRIMARY KEY AUTOINCREMENT,
  name             TEXT NOT NULL,
  recording_sha256 TEXT NOT NULL REFERENCES recordings(sha256),
  format           TEXT NOT NULL,
  status           TEXT NOT NULL CHECK (status IN ('queued', 'running', 'done', 'failed')),
  frames_done      INTEGER NOT NULL DEFAULT 0,
  frames_total     INTEGER NOT NULL DEFAULT 0,
  report           TEXT,
  error            TEXT,
  content_kind     TEXT CHECK (content_kind IN ('demonstration', 'hand_track')),
  content          TEXT,
  created_at       TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(,
  updated_at       TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(
);
CREATE TABLE jobs (
  id             INTEGER PRIMARY KEY AUTOINCREMENT,
  kind           TEXT NOT NULL CHECK (kind IN ('extract', 'learn')),
  demo_id        INTEGER NOT NULL REFERENCES demos(id) ON DELETE CASCADE,
  state          TEXT NOT NULL CHECK (state IN ('queued', 'running', 'done', 'failed')),
  library        TEXT,
  skill          TEXT,
  params         TEXT,
  result_version INTEGER,
  next_job       INTEGER,
  error          TEXT,
  attempts       INTEGER NOT NULL DEFAULT 0,
  created_at     TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(,
  updated_at     TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(
);
CREATE INDEX jobs_by_state ON jobs(state, id);
CREATE TABLE libraries (
  name        TEXT PRIMARY KEY,
  description TEXT NOT NULL DEFAULT '',
  created_at  TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(
);
CREATE TABLE skills (
  library     TEXT NOT NULL REFERENCES libraries(name) ON DELETE CASCADE,
  name        TEXT NOT NULL,
  description TEXT NOT NULL DEFAULT '',
  created_at  TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(,
  PRIMARY KEY (library, name)
);
CREATE TABLE versions (
  library       TEXT NOT NULL,
  skill         TEXT NOT NULL,
  number        INTEGER NOT NULL,
  demo_id       INTEGER REFERENCES demos(id),
  params        TEXT NOT NULL,
  params_digest TEXT NOT NULL,
  skill_json    TEXT NOT NULL,
  digest        TEXT NOT NULL,
  quality       TEXT NOT NULL,
  lineage       TEXT NOT NULL,
  created_at    TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(,
  PRIMARY KEY (library, skill, number),
  FOREIGN KEY (library, skill) REFERENCES skills(library, name) ON DELETE CASCADE
);
CREATE UNIQUE INDEX versions_by_input ON versions(library, skill, demo_id, params_digest)
  WHERE demo_id IS NOT NULL;
CREATE TABLE aliases (
  library TEXT NOT NULL,
  skill   TEXT NOT NULL,
  alias   TEXT NOT NULL,
  version INTEGER NOT NULL,
  PRIMARY KEY (library, skill, alias),
  FOREIGN KEY (library, skill, version) REFERENCES versions(library, skill, number) ON DELETE CASCADE
);
CREATE TABLE tags (
  library TEXT NOT NULL,
  skill   TEXT NOT NULL,
  key     TEXT NOT NULL,
  value   TEXT NOT NULL,
  PRIMARY KEY (library, skill, key),
  FOREIGN KEY (library, skill) REFERENCES skills(library, name) ON DELETE CASCADE
);
)sql",
    // 2: a skill's default alias, which unpinned trajectory requests follow (NULL: the latest).
    R"sql(
ALTER TABLE skills ADD COLUMN default_alias TEXT;
)sql",
    // 3: a version's own description and tags (its content stays immutable; these describe it).
    R"sql(
ALTER TABLE versions ADD COLUMN description TEXT NOT NULL DEFAULT '';
ALTER TABLE versions ADD COLUMN tags TEXT NOT NULL DEFAULT '{}';
)sql",
    // 4: a running job's lease: who holds it and until when (storage/skill_store.hpp).
    R"sql(
ALTER TABLE jobs ADD COLUMN lease_owner TEXT;
ALTER TABLE jobs ADD COLUMN lease_until TEXT;
)sql",
    // 5: API tokens with scopes, their secrets hashed (docs/api.md#tokens).
    R"sql(
CREATE TABLE tokens (
  id            TEXT PRIMARY KEY,
  name          TEXT NOT NULL,
  scope         TEXT NOT NULL CHECK (scope IN ('read', 'write', 'admin')),
  secret_sha256 TEXT NOT NULL,
  created_at    TEXT NOT NULL DEFAULT )sql" MIMIC_NOW R"sql(,
  revoked_at    TEXT
);
)sql",
    // 6: archived versions (storage/skill_store.hpp: set_archived).
    R"sql(
ALTER TABLE versions ADD COLUMN archived INTEGER NOT NULL DEFAULT 0;
)sql",
    // 7: how often a job's worker was killed before it finished (storage/skill_store.hpp: retry_job).
    R"sql(
ALTER TABLE jobs ADD COLUMN worker_kills INTEGER NOT NULL DEFAULT 0;
)sql",
};

#undef MIMIC_NOW

int user_version(Database& db) {
  auto st = db.prepare("PRAGMA user_version");
  st.step();
  return static_cast<int>(st.integer(0));
}

}  // namespace

int latest_schema_version() { return static_cast<int>(kMigrations.size()); }

int migrate(Database& db) {
  int v = user_version(db);
  if (v > latest_schema_version())
    throw SqliteError(SQLITE_ERROR, "the database is at schema version " + std::to_string(v) +
                                        ", newer than this build of mimicd understands (" +
                                        std::to_string(latest_schema_version()) +
                                        "): run a newer mimicd");
  while (v < latest_schema_version()) {
    Transaction tx(db);
    db.exec(kMigrations[static_cast<std::size_t>(v)]);
    ++v;
    db.exec(("PRAGMA user_version = " + std::to_string(v)).c_str());
    tx.commit();
  }
  return v;
}

}  // namespace mimic::storage
