#pragma once
// The SQLite backend of SkillStore: one database file in WAL mode (readers never wait for the
// writer), a small pool of connections so HTTP threads and job workers do not share one.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

#include "storage/skill_store.hpp"
#include "storage/sqlite.hpp"

namespace mimic::storage {

class SqliteStore final : public SkillStore {
 public:
  // Opens (creating if needed) and migrates the database.
  explicit SqliteStore(std::string path, int connections = 8);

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
  // PRAGMA integrity_check: "ok" when the file is sound.
  std::string integrity_check();

 private:
  class Lease;  // a pooled connection, returned on destruction
  Lease connection();

  std::string path_;
  std::mutex mutex_;
  std::condition_variable available_;
  std::vector<std::unique_ptr<Database>> idle_;
};

}  // namespace mimic::storage
