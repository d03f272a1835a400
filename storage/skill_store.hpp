#pragma once
// SkillStore: everything the server keeps, behind an interface sized so that another backend
// (PostgreSQL) can be added without touching the server. Every method is one transaction.
// Errors: NotFound, Conflict (both carry a message naming the thing), and StoreError for what
// the backend itself reports, by kind: the server answers each kind the same way whichever
// backend raised it (each backend's own error type derives from StoreError).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "storage/records.hpp"

namespace mimic::storage {

class NotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
class Conflict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
class StoreError : public std::runtime_error {
 public:
  enum class Kind {
    busy,         // locked or contended: the same request may succeed if tried again
    full,         // no space left for the database
    unavailable,  // the database cannot be reached (a server restarting, a dropped connection)
    other,        // anything else: a bug or a damaged database
  };
  StoreError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Who runs a job: an instance's id (unique per process start), the lease it takes, and how many
// times a job's worker may be killed before the job is failed (docs/reliability.md#hostile-input).
struct Claimant {
  std::string id;
  double lease_seconds = 30;
  std::int64_t max_attempts = 3;
};

struct LearnTarget {
  std::string library, skill;
  std::string params;  // JSON
  std::optional<std::string> demo_set = std::nullopt;  // several demos: JobRow::demo_set
};

class SkillStore {
 public:
  virtual ~SkillStore() = default;

  // Recordings and demos. create_demo records the recording (once per sha256), the demo and
  // its extract job together.
  struct CreatedDemo {
    DemoRow demo;
    JobRow job;
  };
  virtual CreatedDemo create_demo(const RecordingRow& recording, const std::string& name,
                                  const std::optional<LearnTarget>& learn) = 0;
  // The demo an identical upload made (the same recording read as the same format, name and learn
  // target) that has not failed, with its extraction job: an upload sent again is the same demo.
  virtual std::optional<CreatedDemo> find_upload(const RecordingRow& recording, const std::string& name,
                                                 const std::optional<LearnTarget>& learn) = 0;
  virtual DemoRow demo(std::int64_t id) = 0;
  virtual std::vector<DemoRow> demos(std::int64_t limit, std::int64_t after_id) = 0;
  virtual void delete_demo(std::int64_t id) = 0;  // Conflict while a version depends on it (one of its demos)
  virtual bool recording_in_use(const std::string& sha256) = 0;

  // Jobs. A running job is leased: `by` (an instance) holds it until now + lease_seconds, and
  // renews the lease while it works. claim_job takes the oldest job that is queued, or running
  // under a lease that has run out (its instance died: counted as another attempt), and marks it
  // running under `by` (nullopt: none).
  virtual std::optional<JobRow> claim_job(const Claimant& by) = 0;
  // The job's worker was killed from outside (SIGKILL: the kernel's OOM killer, an operator):
  // the job goes back to the queue, its demo too, and true is returned; unless its worker has
  // now been killed by.max_attempts times: then it is failed with its demo (an error saying so)
  // and false returned, so a job that takes its worker down cannot do so forever. Only while
  // `by` holds it (else Conflict). A server that dies while a job runs is not counted: the job
  // ran in a worker of its own, so its death was none of the job's doing (requeue_interrupted).
  virtual bool retry_job(const Claimant& by, std::int64_t job_id) = 0;
  // Extends the lease of every job `by` runs; returns how many it holds.
  virtual int renew_leases(const Claimant& by) = 0;
  virtual JobRow job(std::int64_t id) = 0;
  // Jobs with id > after_id matching every filter given, oldest first, at most `limit`.
  struct JobFilter {
    std::optional<Status> state;
    std::optional<JobKind> kind;
    std::optional<std::int64_t> demo_id;
  };
  virtual std::vector<JobRow> jobs(const JobFilter& filter, std::int64_t limit, std::int64_t after_id) = 0;
  virtual JobRow enqueue_learn(std::int64_t demo_id, const LearnTarget& target) = 0;
  virtual void set_progress(std::int64_t demo_id, std::int64_t done, std::int64_t total) = 0;
  // Extraction finished: stores the content and report, marks demo and job done, and enqueues
  // the learn job the upload asked for (returned).
  // These three finish a job only while `by` holds its lease: once another instance has claimed
  // it, Conflict, and nothing is written (a job is done once, whoever finishes last).
  virtual std::optional<JobRow> finish_extraction(const Claimant& by, std::int64_t job_id, const std::string& content_kind,
                                                  const std::string& content,
                                                  const std::string& report) = 0;
  virtual void fail_job(const Claimant& by, std::int64_t job_id, const std::string& error_json) = 0;
  // A queued job ends failed with `error_json` (its demo too, for an extraction) and is returned;
  // Conflict when it is running or has ended (a claim and a cancel never both win), NotFound.
  virtual JobRow cancel_job(std::int64_t job_id, const std::string& error_json) = 0;
  // Learning finished: the new version (or the identical existing one), job done. A version from
  // several demos (v.distribution) is stored with its distribution and demos as
  // add_distribution_version stores them.
  virtual VersionRow finish_learning(const Claimant& by, std::int64_t job_id, const NewVersion& v) = 0;
  // After a restart: running jobs (and their demos) no one holds go back to the queue: SQLite,
  // every one (one server per data folder); PostgreSQL, those whose lease has run out. Returns how many.
  virtual int requeue_interrupted() = 0;
  virtual std::map<std::string, std::int64_t> job_counts() = 0;

  // Libraries, skills, versions, aliases, tags.
  virtual LibraryRow create_library(const std::string& name, const std::string& description) = 0;
  // Libraries by name; `prefix` filters ("" all).
  virtual std::vector<LibraryRow> libraries(const Page& page, const std::string& prefix) = 0;
  virtual LibraryRow library(const std::string& name) = 0;
  virtual void delete_library(const std::string& name) = 0;
  // Skills by name; with `tag` (key, value) only those carrying it.
  virtual std::vector<SkillRow> skills(const std::string& library, const Page& page,
                                       const std::optional<std::pair<std::string, std::string>>& tag) = 0;
  virtual SkillRow skill(const std::string& library, const std::string& name) = 0;
  // What a PATCH of a skill changes (absent: unchanged).
  struct SkillUpdate {
    std::optional<std::string> description;
    std::optional<std::map<std::string, std::string>> tags;  // replaced as a whole
    std::optional<std::optional<std::string>> default_alias;  // an existing alias, or nullopt: none
  };
  // NotFound for a default alias the skill does not have.
  virtual void update_skill(const std::string& library, const std::string& name, const SkillUpdate& update) = 0;
  // Versions by number (page.after: a number as text).
  virtual std::vector<VersionRow> versions(const std::string& library, const std::string& skill, const Page& page) = 0;
  virtual VersionRow version(const std::string& library, const std::string& skill, std::int64_t n) = 0;
  // A version's description and tags (JSON object of strings), each when given; NotFound.
  virtual void update_version(const std::string& library, const std::string& skill, std::int64_t n,
                              const std::optional<std::string>& description, const std::optional<std::string>& tags_json) = 0;
  // Archives (or restores) a version: kept, and served when asked for by number, but never what
  // an unpinned request gets as the latest, and no alias may point at it. Conflict when an alias
  // points at it (archiving) or for aliasing an archived one (set_alias); NotFound.
  virtual void set_archived(const std::string& library, const std::string& skill, std::int64_t n, bool archived) = 0;
  // Deletes a skill with its versions, aliases and tags (its numbers may then be learned again);
  // Conflict while a learn job for it is queued or running; NotFound.
  virtual void delete_skill(const std::string& library, const std::string& skill) = 0;
  // Cheap look-ups for the trajectory hot path (no skill document read): the highest version
  // number (NotFound when the skill has none), and a version's digest.
  virtual std::int64_t latest_version(const std::string& library, const std::string& skill) = 0;
  virtual std::string version_digest(const std::string& library, const std::string& skill, std::int64_t n) = 0;
  // Version number and digest of LIB/SKILL at version n, else at alias, else at the skill's
  // default alias, else the latest, in one query (NotFound naming what is missing).
  struct ResolvedVersion {
    std::int64_t number = 0;
    std::string digest;
  };
  virtual ResolvedVersion resolve_version(const std::string& library, const std::string& skill,
                                          std::optional<std::int64_t> n, const std::optional<std::string>& alias) = 0;
  // A version learned from several demos (docs/promp.md), with its distribution (JSON) and the demos
  // (each then kept from delete_demo): the new version, or the identical existing one (the same
  // demo_id and params_digest, which names the demos). NotFound for a missing library.
  virtual VersionRow add_distribution_version(const std::string& library, const std::string& skill, const NewVersion& v,
                                              const std::vector<std::int64_t>& demo_ids, const std::string& document) = 0;
  // A version's distribution (JSON), none for a version learned from one demo.
  virtual std::optional<std::string> version_distribution(const std::string& library, const std::string& skill,
                                                          std::int64_t n) = 0;
  // The local demos a version was learned from, in input order: its one demo, or each of several
  // (as add_distribution_version stored them); none for an imported (or migrated) version, whose
  // demos are another store's. NotFound for a missing version.
  virtual std::vector<std::int64_t> version_demos(const std::string& library, const std::string& skill,
                                                  std::int64_t n) = 0;
  // The same for every version numbered first to last, in one query (a listing's page), by number;
  // a number with no version is absent.
  virtual std::map<std::int64_t, std::vector<std::int64_t>> version_demos(const std::string& library, const std::string& skill,
                                                                          std::int64_t first, std::int64_t last) = 0;
  // The version an identical (demo, params) already produced, if any.
  virtual std::optional<VersionRow> find_version(const std::string& library, const std::string& skill,
                                                 std::int64_t demo_id, const std::string& params_digest) = 0;
  virtual std::int64_t resolve_alias(const std::string& library, const std::string& skill,
                                     const std::string& alias) = 0;
  virtual void set_alias(const std::string& library, const std::string& skill,
                         const std::string& alias, std::int64_t version) = 0;
  // Conflict while it is the skill's default alias.
  virtual void delete_alias(const std::string& library, const std::string& skill,
                            const std::string& alias) = 0;

  // Export / import of a whole library (skills, versions, aliases, tags) as one document.
  // A version learned from several demos carries its distribution (docs/promp.md); its demos stay
  // behind (an import names none: demo_id is null, as for every imported version), their names and
  // recordings' sha256 in its lineage.
  struct SkillExport {
    SkillRow skill;
    std::vector<VersionRow> versions;
    std::map<std::int64_t, std::string> distributions = {};  // version number -> document (JSON)
  };
  struct LibraryExport {
    LibraryRow library;
    std::vector<SkillExport> skills;
  };
  virtual LibraryExport export_library(const std::string& name) = 0;
  virtual void import_library(const LibraryExport& doc) = 0;  // Conflict if it exists

  // API tokens. create_token: Conflict when the id exists; revoke_token: NotFound for an unknown
  // id, and a token revoked before stays revoked (its first revocation time kept).
  virtual TokenRow create_token(const std::string& id, const std::string& name, const std::string& scope,
                                const std::string& secret_sha256) = 0;
  virtual std::vector<TokenRow> tokens() = 0;
  virtual std::optional<TokenRow> token(const std::string& id) = 0;
  virtual TokenRow revoke_token(const std::string& id) = 0;

  virtual std::int64_t database_bytes() = 0;
};

}  // namespace mimic::storage
