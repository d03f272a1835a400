#pragma once
// Shared by the two halves of SqliteStore (jobs/demos and the library): the connection lease and
// row readers.
#include "storage/row_columns.hpp"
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

// Now as SQL, in the text form every timestamp has (ISO 8601, UTC, milliseconds).
inline constexpr const char* kNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

DemoRow demo(const Statement& st);

JobRow job(const Statement& st);

VersionRow version(const Statement& st);

}  // namespace rows
}  // namespace mimic::storage
