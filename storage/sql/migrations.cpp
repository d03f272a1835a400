#include "storage/sql/migrations.hpp"

#include <string>
#include <string_view>

namespace mimic::storage {

namespace schema {

// 1 on both: the skill library.
const char* const kLibrary = R"sql(
CREATE TABLE recordings (
  sha256     TEXT PRIMARY KEY,
  size       {integer} NOT NULL,
  format     TEXT NOT NULL,
  created_at TEXT NOT NULL DEFAULT ({now})
);
CREATE TABLE demos (
  id               {id},
  name             TEXT NOT NULL,
  recording_sha256 TEXT NOT NULL REFERENCES recordings(sha256),
  format           TEXT NOT NULL,
  status           TEXT NOT NULL CHECK (status IN ('queued', 'running', 'done', 'failed')),
  frames_done      {integer} NOT NULL DEFAULT 0,
  frames_total     {integer} NOT NULL DEFAULT 0,
  report           TEXT,
  error            TEXT,
  content_kind     TEXT CHECK (content_kind IN ('demonstration', 'hand_track')),
  content          TEXT,
  created_at       TEXT NOT NULL DEFAULT ({now}),
  updated_at       TEXT NOT NULL DEFAULT ({now})
);
CREATE TABLE jobs (
  id             {id},
  kind           TEXT NOT NULL CHECK (kind IN ('extract', 'learn')),
  demo_id        {integer} NOT NULL REFERENCES demos(id) ON DELETE CASCADE,
  state          TEXT NOT NULL CHECK (state IN ('queued', 'running', 'done', 'failed')),
  library        {name},
  skill          {name},
  params         TEXT,
  result_version {integer},
  next_job       {integer},
  error          TEXT,
  attempts       {integer} NOT NULL DEFAULT 0,
  created_at     TEXT NOT NULL DEFAULT ({now}),
  updated_at     TEXT NOT NULL DEFAULT ({now})
);
CREATE INDEX jobs_by_state ON jobs(state, id);
CREATE TABLE libraries (
  name        {name} PRIMARY KEY,
  description TEXT NOT NULL DEFAULT '',
  created_at  TEXT NOT NULL DEFAULT ({now})
);
CREATE TABLE skills (
  library     {name} NOT NULL REFERENCES libraries(name) ON DELETE CASCADE,
  name        {name} NOT NULL,
  description TEXT NOT NULL DEFAULT '',
  created_at  TEXT NOT NULL DEFAULT ({now}),
  PRIMARY KEY (library, name)
);
CREATE TABLE versions (
  library       {name} NOT NULL,
  skill         {name} NOT NULL,
  number        {integer} NOT NULL,
  demo_id       {integer} REFERENCES demos(id),
  params        TEXT NOT NULL,
  params_digest TEXT NOT NULL,
  skill_json    TEXT NOT NULL,
  digest        TEXT NOT NULL,
  quality       TEXT NOT NULL,
  lineage       TEXT NOT NULL,
  created_at    TEXT NOT NULL DEFAULT ({now}),
  PRIMARY KEY (library, skill, number),
  FOREIGN KEY (library, skill) REFERENCES skills(library, name) ON DELETE CASCADE
);
CREATE UNIQUE INDEX versions_by_input ON versions(library, skill, demo_id, params_digest)
  WHERE demo_id IS NOT NULL;
CREATE TABLE aliases (
  library {name} NOT NULL,
  skill   {name} NOT NULL,
  alias   {name} NOT NULL,
  version {integer} NOT NULL,
  PRIMARY KEY (library, skill, alias),
  FOREIGN KEY (library, skill, version) REFERENCES versions(library, skill, number) ON DELETE CASCADE
);
CREATE TABLE tags (
  library {name} NOT NULL,
  skill   {name} NOT NULL,
  key     {name} NOT NULL,
  value   TEXT NOT NULL,
  PRIMARY KEY (library, skill, key),
  FOREIGN KEY (library, skill) REFERENCES skills(library, name) ON DELETE CASCADE
);
)sql";

// Unpinned trajectory requests follow it (NULL: the latest).
const char* const kDefaultAlias = R"sql(
ALTER TABLE skills ADD COLUMN default_alias {name};
)sql";

// Its content stays immutable; these describe it.
const char* const kVersionNotes = R"sql(
ALTER TABLE versions ADD COLUMN description TEXT NOT NULL DEFAULT '';
ALTER TABLE versions ADD COLUMN tags TEXT NOT NULL DEFAULT '{}';
)sql";

// storage/skill_store.hpp: claim_job.
const char* const kLeases = R"sql(
ALTER TABLE jobs ADD COLUMN lease_owner TEXT;
ALTER TABLE jobs ADD COLUMN lease_until TEXT;
)sql";

// docs/api.md#tokens.
const char* const kTokens = R"sql(
CREATE TABLE tokens (
  id            TEXT PRIMARY KEY,
  name          TEXT NOT NULL,
  scope         TEXT NOT NULL CHECK (scope IN ('read', 'write', 'admin')),
  secret_sha256 TEXT NOT NULL,
  created_at    TEXT NOT NULL DEFAULT ({now}),
  revoked_at    TEXT
);
)sql";

// storage/skill_store.hpp: set_archived.
const char* const kArchived = R"sql(
ALTER TABLE versions ADD COLUMN archived INTEGER NOT NULL DEFAULT 0;
)sql";

// storage/skill_store.hpp: retry_job.
const char* const kWorkerKills = R"sql(
ALTER TABLE jobs ADD COLUMN worker_kills {integer} NOT NULL DEFAULT 0;
)sql";

// A version learned from several demos (docs/promp.md): the distribution served with it (JSON,
// learn/promp/promp_json.hpp), and every demo it was learned from, in order (a demo in use is
// not deleted: SqlStore::delete_demo).
const char* const kVersionDistributions = R"sql(
CREATE TABLE version_distributions (
  library  {name} NOT NULL,
  skill    {name} NOT NULL,
  version  {integer} NOT NULL,
  document TEXT NOT NULL,
  PRIMARY KEY (library, skill, version),
  FOREIGN KEY (library, skill, version) REFERENCES versions(library, skill, number) ON DELETE CASCADE
);
CREATE TABLE version_demos (
  library  {name} NOT NULL,
  skill    {name} NOT NULL,
  version  {integer} NOT NULL,
  position {integer} NOT NULL,
  demo_id  {integer} NOT NULL,
  PRIMARY KEY (library, skill, version, position),
  FOREIGN KEY (library, skill, version) REFERENCES versions(library, skill, number) ON DELETE CASCADE
);
CREATE INDEX version_demos_by_demo ON version_demos(demo_id);
)sql";

// A learn job from several demos (docs/promp.md): the demos and whether outliers are left out, as
// JSON {"demos": [ids], "exclude_outliers": bool}; NULL for a job learning from one demo.
const char* const kJobDemoSets = R"sql(
ALTER TABLE jobs ADD COLUMN demo_set TEXT;
)sql";

}  // namespace schema

namespace {

// A step in the dialect's words.
std::string in_dialect(std::string sql, const SqlDialect& d) {
  const std::pair<std::string_view, std::string_view> words[] = {
      {"{id}", d.types.id}, {"{integer}", d.types.integer}, {"{name}", d.types.name}, {"{now}", d.now}};
  for (const auto& [word, meaning] : words)
    for (auto at = sql.find(word); at != std::string::npos; at = sql.find(word, at + meaning.size()))
      sql.replace(at, word.size(), meaning);
  return sql;
}

}  // namespace

int migrate(SqlConnection& c, const SqlDialect& d) {
  const int latest = static_cast<int>(d.migrations.size());
  // One transaction for all pending migrations: an instance that dies halfway leaves the database
  // as it found it.
  SqlTransaction tx(c, d.begin_write);
  if (*d.version_prologue) c.exec(d.version_prologue);
  int v = static_cast<int>(c.query(d.version_read).integer(0, 0));
  if (v > latest)
    c.refuse("the database is at schema version " + std::to_string(v) + ", newer than this build of mimicd understands (" +
             std::to_string(latest) + "): run a newer mimicd");
  for (; v < latest; ++v) {
    for (const char* step : d.migrations[static_cast<std::size_t>(v)]) c.exec(in_dialect(step, d).c_str());
    c.exec((d.version_set + std::to_string(v + 1)).c_str());
  }
  tx.commit();
  return v;
}

}  // namespace mimic::storage
