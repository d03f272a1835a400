#pragma once
// Shared by the two halves of SqliteStore (jobs/demos and the library): the connection lease and
// row readers.
#include "storage/sqlite_store.hpp"

namespace mimic::storage {

class SqliteStore::Lease {
 public:
  Lease(SqliteStore& store, std::unique_ptr<Database> db) : store_(store), db_(std::move(db)) {}
  ~Lease() {
    std::lock_guard lock(store_.mutex_);
    store_.idle_.push_back(std::move(db_));
    store_.available_.notify_one();
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
  Database& operator*() { return *db_; }
  Database* operator->() { return db_.get(); }

 private:
  SqliteStore& store_;
  std::unique_ptr<Database> db_;
};

namespace rows {

inline constexpr const char* kDemoColumns =
    "id, name, recording_sha256, format, status, frames_done, frames_total, report, error, "
    "content_kind, content, created_at, updated_at";
DemoRow demo(const Statement& st);

inline constexpr const char* kJobColumns =
    "id, kind, demo_id, state, library, skill, params, result_version, error, attempts, created_at, "
    "updated_at, next_job";
JobRow job(const Statement& st);

inline constexpr const char* kVersionColumns =
    "library, skill, number, demo_id, params, params_digest, skill_json, digest, quality, lineage, "
    "created_at, description, tags";
VersionRow version(const Statement& st);

}  // namespace rows
}  // namespace mimic::storage
