#pragma once
// Shared by the two halves of PgStore (jobs/demos and the library): the connection lease, row
// readers and the timestamp expression.
#include "storage/postgres_store.hpp"
#include "storage/row_columns.hpp"

namespace mimic::storage {

class PgStore::Lease {
 public:
  Lease(PgStore& store, std::unique_ptr<PgConnection> c) : store_(store), c_(std::move(c)) {}
  ~Lease() {
    std::lock_guard lock(store_.mutex_);
    store_.idle_.push_back(std::move(c_));
    store_.available_.notify_one();
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
  PgConnection& operator*() { return *c_; }
  PgConnection* operator->() { return c_.get(); }

 private:
  PgStore& store_;
  std::unique_ptr<PgConnection> c_;
};

namespace pg {

// Now, as the SQLite backend writes it (ISO 8601, UTC, milliseconds).
inline constexpr const char* kNow = "to_char(now() AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')";

// Now + the lease whose length (seconds) is parameter $n, in the same text form.
std::string lease_until(int n);

DemoRow demo(const PgRows& r, int row);
JobRow job(const PgRows& r, int row);
VersionRow version(const PgRows& r, int row);
// A listing's limit as a parameter: NULL (no limit) for -1.
std::optional<std::int64_t> limit_of(std::int64_t limit);

}  // namespace pg
}  // namespace mimic::storage
