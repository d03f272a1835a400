#pragma once
// Schema migrations. The tables are written once, in steps both dialects share: {id}, {integer},
// {name} and {now} stand for the dialect's words (SqlDialect::types and ::now). Each dialect's
// history (SqlDialect::migrations) says which steps, with steps of its own, make each of its
// schema versions, numbered on its own (databases in use are at those numbers). Pending
// migrations run at start-up, in one transaction; a database newer than this build is refused.
#include "storage/sql/sql_store.hpp"

namespace mimic::storage {

namespace schema {
extern const char* const kLibrary;       // recordings, demos, jobs, libraries, skills, versions, aliases, tags
extern const char* const kDefaultAlias;  // a skill's default alias, which unpinned requests follow
extern const char* const kVersionNotes;  // a version's own description and tags
extern const char* const kLeases;        // a running job's lease: who holds it and until when
extern const char* const kTokens;        // API tokens with scopes, their secrets hashed
extern const char* const kArchived;      // archived versions
extern const char* const kWorkerKills;   // how often a job's worker was killed before it finished
extern const char* const kVersionDistributions;  // a version learned from several demos: its distribution
extern const char* const kJobDemoSets;   // a learn job from several demos: the demos it learns from
}  // namespace schema

// Brings the database to the dialect's latest version; returns it. Throws the connection's own
// error (SqlConnection::refuse) for a newer database.
int migrate(SqlConnection& c, const SqlDialect& d);

}  // namespace mimic::storage
