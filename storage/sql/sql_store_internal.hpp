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

// The version (lib, skill) gets for `v`, inside the caller's write transaction: the existing one
// learned from the same demo and parameters, else the next number, inserted (`inserted` says which).
// The library must exist (NotFound); the skill's row is made and locked, so instances learning
// versions of one skill at once take turns here and each gets its own number.
struct NumberedVersion {
  std::int64_t number = 0;
  bool inserted = false;
};
inline NumberedVersion number_version(SqlConnection& c, const SqlDialect& d, const std::string& lib,
                                      const std::string& skill, const NewVersion& v) {
  if (c.query("SELECT 1 FROM libraries WHERE name = $1", {lib}).empty())
    throw NotFound("library '" + lib + "' does not exist");
  // A version from several demos names each: one deleted while its job ran is refused here, the
  // rows locked so that no delete passes between this check and the version_demos rows.
  for (const std::int64_t id : v.demo_ids)
    if (c.query(std::string("SELECT 1 FROM demos WHERE id = $1") + d.lock_rows, {id}).empty())
      throw NotFound("demo " + std::to_string(id) + " does not exist (deleted while the version was learned)");
  c.query("INSERT INTO skills (library, name) VALUES ($1, $2) ON CONFLICT DO NOTHING", {lib, skill});
  c.query(std::string("SELECT 1 FROM skills WHERE library = $1 AND name = $2") + d.lock_rows, {lib, skill});
  if (auto e = c.query("SELECT number FROM versions WHERE library = $1 AND skill = $2 AND demo_id = $3 AND params_digest = $4",
                       {lib, skill, v.demo_id, v.params_digest});
      !e.empty())
    return {e.integer(0, 0), false};
  const std::int64_t number =
      c.query("SELECT COALESCE(MAX(number), 0) + 1 FROM versions WHERE library = $1 AND skill = $2", {lib, skill}).integer(0, 0);
  c.query("INSERT INTO versions (library, skill, number, demo_id, params, params_digest, skill_json, digest, quality, lineage) "
          "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)",
          {lib, skill, number, v.demo_id, v.params, v.params_digest, v.skill_json, v.digest, v.quality, v.lineage});
  return {number, true};
}

// A version from several demos: its distribution and its demos (in order), beside its row.
inline void insert_distribution(SqlConnection& c, const std::string& lib, const std::string& skill, std::int64_t number,
                                const std::string& document, const std::vector<std::int64_t>& demo_ids) {
  c.query("INSERT INTO version_distributions (library, skill, version, document) VALUES ($1, $2, $3, $4)",
          {lib, skill, number, document});
  for (std::size_t i = 0; i < demo_ids.size(); ++i)
    c.query("INSERT INTO version_demos (library, skill, version, position, demo_id) VALUES ($1, $2, $3, $4, $5)",
            {lib, skill, number, static_cast<std::int64_t>(i), demo_ids[i]});
}

inline VersionRow version_numbered(SqlConnection& c, const std::string& lib, const std::string& skill, std::int64_t number) {
  auto r = c.query(std::string("SELECT ") + kVersion.columns + " FROM versions WHERE library = $1 AND skill = $2 AND number = $3",
                   {lib, skill, number});
  return version(r, 0);
}

}  // namespace rows
}  // namespace mimic::storage
