#pragma once
// Shared by the parts of SqlStore (jobs and demos, the library, tokens) and the backends' extras:
// the connection lease and the row readers.
#include "storage/sql/row_columns.hpp"
#include "storage/sql/sql_store.hpp"

namespace mimic::storage {

class SqlStore::Lease {
 public:
  Lease(SqlStore& store, std::unique_ptr<SqlConnection> c) : store_(store), c_(std::move(c)) {}
  ~Lease() {
    std::lock_guard lock(store_.mutex_);
    store_.idle_.push_back(std::move(c_));
    store_.available_.notify_one();
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
  SqlConnection& operator*() { return *c_; }
  SqlConnection* operator->() { return c_.get(); }

 private:
  SqlStore& store_;
  std::unique_ptr<SqlConnection> c_;
};

namespace rows {

inline DemoRow demo(const SqlRows& r, int i) { return read_row(r, i, kDemo); }
inline JobRow job(const SqlRows& r, int i) { return read_row(r, i, kJob); }
inline VersionRow version(const SqlRows& r, int i) { return read_row(r, i, kVersion); }

// A listing's limit as a parameter: -1 (all) as the largest LIMIT both dialects take.
inline std::int64_t limit_of(std::int64_t limit) { return limit < 0 ? INT64_MAX : limit; }

}  // namespace rows
}  // namespace mimic::storage
