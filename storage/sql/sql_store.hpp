#pragma once
// SqlStore: the SkillStore over a SQL database, written once for SQLite and PostgreSQL. What
// differs between them is a SqlDialect, SQL text only (storage/sqlite/sqlite_store.cpp and
// storage/postgres/postgres_store.cpp each hold theirs), and the connection (storage/sql/sql.hpp); the
// logic, the transactions, the row readers and the connection pool are here
// (docs/postgresql.md#one-store-two-dialects).
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "storage/skill_store.hpp"
#include "storage/sql/sql.hpp"

namespace mimic::storage {

struct SqlDialect {
  // The schema's words for what the shared migration steps (storage/sql/migrations.hpp) write as
  // {id}, {integer} and {name}.
  struct Types {
    const char* id;       // an integer key the database assigns
    const char* integer;  // 64-bit
    const char* name;     // text that sorts and compares bytewise (listings page alike)
  } types;
  // The dialect's own history of schema versions: version i is made by the steps migrations[i - 1].
  std::vector<std::vector<const char*>> migrations;
  // Where the schema version is kept: read, and set (the number follows the text); the
  // prologue runs first in the migrating transaction.
  const char* version_read;
  const char* version_set;
  const char* version_prologue = "";

  // Now, as SQL, in the text form every timestamp has (ISO 8601, UTC, milliseconds) ({now} in the
  // schema), and now + the seconds parameter $n holds, in the same form.
  const char* now;
  std::string (*now_plus_seconds)(int n);
  // BEGIN for a transaction that writes, and for one that only reads but reads one snapshot.
  const char* begin_write;
  const char* begin_snapshot;
  const char* token_order;     // the order tokens were issued in
  const char* database_bytes;  // SQL: the database's size in bytes
  // After a SELECT of rows the transaction goes on to change: " FOR UPDATE" where rows are locked
  // one by one; none where a write transaction holds the whole database.
  const char* lock_rows = "";
  // After the SELECT that picks the job to claim: instances polling one queue skip each other's.
  const char* skip_locked = "";
  // Whether several servers share the database: then a running job is its holder's until its
  // lease runs out; else (SQLite: one server per data folder) a job running at start was interrupted.
  bool shared = false;
};

// Answers resolve_version gave, kept between calls until what they resolve to may have changed
// (PostgreSQL: storage/postgres/postgres_resolutions.hpp). find's generation goes to remember, which keeps
// nothing when a change came in between.
class ResolutionCache {
 public:
  struct Lookup {
    std::optional<SkillStore::ResolvedVersion> hit;
    std::uint64_t generation;
  };
  virtual ~ResolutionCache() = default;
  virtual Lookup find(const std::string& key) = 0;
  virtual void remember(std::uint64_t generation, const std::string& key, const SkillStore::ResolvedVersion& v) = 0;
  // After this instance changed what resolves to what.
  virtual void forget_all() = 0;
};

class SqlStore : public SkillStore {
 public:
  using Connect = std::function<std::unique_ptr<SqlConnection>()>;
  // Opens one connection and migrates the database; up to `connections` are opened as needed.
  SqlStore(const SqlDialect& dialect, Connect connect, int connections);
  ~SqlStore() override = default;

  CreatedDemo create_demo(const RecordingRow& recording, const std::string& name,
                          const std::optional<LearnTarget>& learn) override;
  std::optional<CreatedDemo> find_upload(const RecordingRow& recording, const std::string& name,
                                         const std::optional<LearnTarget>& learn) override;
  DemoRow demo(std::int64_t id) override;
  std::vector<DemoRow> demos(std::int64_t limit, std::int64_t after_id) override;
  void delete_demo(std::int64_t id) override;
  bool recording_in_use(const std::string& sha256) override;

  std::optional<JobRow> claim_job(const Claimant& by) override;
  bool retry_job(const Claimant& by, std::int64_t job_id) override;
  int renew_leases(const Claimant& by) override;
  JobRow job(std::int64_t id) override;
  std::vector<JobRow> jobs(const JobFilter& filter, std::int64_t limit, std::int64_t after_id) override;
  JobRow enqueue_learn(std::int64_t demo_id, const LearnTarget& target) override;
  void set_progress(std::int64_t demo_id, std::int64_t done, std::int64_t total) override;
  std::optional<JobRow> finish_extraction(const Claimant& by, std::int64_t job_id, const std::string& content_kind,
                                          const std::string& content, const std::string& report) override;
  void fail_job(const Claimant& by, std::int64_t job_id, const std::string& error_json) override;
  JobRow cancel_job(std::int64_t job_id, const std::string& error_json) override;
  VersionRow finish_learning(const Claimant& by, std::int64_t job_id, const NewVersion& v) override;
  // storage/sql/sql_store_distributions.cpp
  VersionRow add_distribution_version(const std::string& library, const std::string& skill, const NewVersion& v,
                                      const std::vector<std::int64_t>& demo_ids, const std::string& document) override;
  std::optional<std::string> version_distribution(const std::string& library, const std::string& skill,
                                                  std::int64_t n) override;
  std::vector<std::int64_t> version_demos(const std::string& library, const std::string& skill, std::int64_t n) override;
  std::map<std::int64_t, std::vector<std::int64_t>> version_demos(const std::string& library, const std::string& skill,
                                                                  std::int64_t first, std::int64_t last) override;
  int requeue_interrupted() override;
  std::map<std::string, std::int64_t> job_counts() override;

  LibraryRow create_library(const std::string& name, const std::string& description) override;
  std::vector<LibraryRow> libraries(const Page& page, const std::string& prefix) override;
  LibraryRow library(const std::string& name) override;
  void delete_library(const std::string& name) override;
  std::vector<SkillRow> skills(const std::string& library, const Page& page,
                               const std::optional<std::pair<std::string, std::string>>& tag) override;
  SkillRow skill(const std::string& library, const std::string& name) override;
  void update_skill(const std::string& library, const std::string& name, const SkillUpdate& update) override;
  std::vector<VersionRow> versions(const std::string& library, const std::string& skill, const Page& page) override;
  VersionRow version(const std::string& library, const std::string& skill, std::int64_t n) override;
  void update_version(const std::string& library, const std::string& skill, std::int64_t n,
                      const std::optional<std::string>& description, const std::optional<std::string>& tags_json) override;
  void set_archived(const std::string& library, const std::string& skill, std::int64_t n, bool archived) override;
  void delete_skill(const std::string& library, const std::string& skill) override;
  std::int64_t latest_version(const std::string& library, const std::string& skill) override;
  std::string version_digest(const std::string& library, const std::string& skill, std::int64_t n) override;
  ResolvedVersion resolve_version(const std::string& library, const std::string& skill, std::optional<std::int64_t> n,
                                  const std::optional<std::string>& alias) override;
  std::optional<VersionRow> find_version(const std::string& library, const std::string& skill,
                                         std::int64_t demo_id, const std::string& params_digest) override;
  std::int64_t resolve_alias(const std::string& library, const std::string& skill,
                             const std::string& alias) override;
  void set_alias(const std::string& library, const std::string& skill, const std::string& alias,
                 std::int64_t version) override;
  void delete_alias(const std::string& library, const std::string& skill, const std::string& alias) override;

  LibraryExport export_library(const std::string& name) override;
  void import_library(const LibraryExport& doc) override;

  TokenRow create_token(const std::string& id, const std::string& name, const std::string& scope,
                        const std::string& secret_sha256) override;
  std::vector<TokenRow> tokens() override;
  std::optional<TokenRow> token(const std::string& id) override;
  TokenRow revoke_token(const std::string& id) override;

  std::int64_t database_bytes() override;

 protected:
  class Lease;  // a pooled connection, returned on destruction
  Lease connection();
  // From then on resolve_version keeps its answers there (set once, before the store is used).
  void keep_resolutions(std::unique_ptr<ResolutionCache> cache) { resolutions_ = std::move(cache); }

 private:
  // Declared at the top of a method that changes what requests resolve to: the kept answers are
  // dropped when it returns (after its commit), whatever the outcome.
  struct ForgetResolutions {
    ResolutionCache* cache;
    ~ForgetResolutions() {
      if (cache) cache->forget_all();
    }
  };
  ForgetResolutions changing_resolutions() { return {resolutions_.get()}; }

  const SqlDialect& d_;
  Connect connect_;
  std::mutex mutex_;
  std::condition_variable available_;
  std::vector<std::unique_ptr<SqlConnection>> idle_;
  int open_ = 0, max_open_ = 0;
  std::unique_ptr<ResolutionCache> resolutions_;
};

}  // namespace mimic::storage
