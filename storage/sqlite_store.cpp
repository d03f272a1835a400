// SqliteStore: the connection pool, recordings, demos and jobs.
#include "storage/sqlite_store.hpp"

#include <cstdio>

#include "storage/migrations.hpp"
#include "storage/sqlite_store_internal.hpp"

namespace mimic::storage {

const char* to_string(Status s) {
  switch (s) {
    case Status::queued: return "queued";
    case Status::running: return "running";
    case Status::done: return "done";
    case Status::failed: return "failed";
  }
  return "failed";
}

Status parse_status(const std::string& s) {
  if (s == "queued") return Status::queued;
  if (s == "running") return Status::running;
  if (s == "done") return Status::done;
  return Status::failed;
}

const char* to_string(JobKind k) { return k == JobKind::extract ? "extract" : "learn"; }

namespace rows {

DemoRow demo(const Statement& st) {
  DemoRow d;
  d.id = st.integer(0);
  d.name = st.text(1);
  d.recording_sha256 = st.text(2);
  d.format = st.text(3);
  d.status = parse_status(st.text(4));
  d.frames_done = st.integer(5);
  d.frames_total = st.integer(6);
  d.report = st.optional_text(7);
  d.error = st.optional_text(8);
  d.content_kind = st.optional_text(9);
  d.content = st.optional_text(10);
  d.created_at = st.text(11);
  d.updated_at = st.text(12);
  return d;
}

JobRow job(const Statement& st) {
  JobRow j;
  j.id = st.integer(0);
  j.kind = st.text(1) == "extract" ? JobKind::extract : JobKind::learn;
  j.demo_id = st.integer(2);
  j.state = parse_status(st.text(3));
  j.library = st.optional_text(4);
  j.skill = st.optional_text(5);
  j.params = st.optional_text(6);
  j.result_version = st.optional_integer(7);
  j.error = st.optional_text(8);
  j.attempts = st.integer(9);
  j.created_at = st.text(10);
  j.updated_at = st.text(11);
  j.next_job = st.optional_integer(12);
  j.lease_owner = st.optional_text(13);
  j.lease_until = st.optional_text(14);
  return j;
}

VersionRow version(const Statement& st) {
  VersionRow v;
  v.library = st.text(0);
  v.skill = st.text(1);
  v.number = st.integer(2);
  v.demo_id = st.optional_integer(3);
  v.params = st.text(4);
  v.params_digest = st.text(5);
  v.skill_json = st.text(6);
  v.digest = st.text(7);
  v.quality = st.text(8);
  v.lineage = st.text(9);
  v.created_at = st.text(10);
  v.description = st.text(11);
  v.tags = st.text(12);
  v.archived = st.integer(13) != 0;
  return v;
}

}  // namespace rows

namespace {
using rows::kNow;

JobRow load_job(Database& db, std::int64_t id) {
  auto st = db.prepare(std::string("SELECT ") + rows::kJobColumns + " FROM jobs WHERE id = ?");
  st.bind(1, id);
  if (!st.step()) throw NotFound("job " + std::to_string(id) + " does not exist");
  return rows::job(st);
}

// strftime's modifier for now + the lease.
std::string lease_modifier(const Claimant& by) {
  char m[64];
  std::snprintf(m, sizeof m, "+%.3f seconds", by.lease_seconds);
  return m;
}

// Finishing a job is for the instance that holds its lease (in the same transaction).
void require_lease(Database& db, std::int64_t job_id, const Claimant& by) {
  auto st = db.prepare("SELECT 1 FROM jobs WHERE id = ? AND state = 'running' AND lease_owner = ?");
  st.bind(1, job_id).bind(2, by.id);
  if (!st.step())
    throw Conflict("job " + std::to_string(job_id) + " is no longer held by " + by.id +
                   " (its lease ran out and another instance claimed it, or it ended)");
}

JobRow insert_learn_job(Database& db, std::int64_t demo_id, const LearnTarget& t) {
  db.prepare("INSERT INTO jobs (kind, demo_id, state, library, skill, params) VALUES ('learn', ?, 'queued', ?, ?, ?)")
      .bind(1, demo_id)
      .bind(2, t.library)
      .bind(3, t.skill)
      .bind(4, t.params)
      .run();
  return load_job(db, db.last_insert_id());
}

}  // namespace

SqliteStore::SqliteStore(std::string path, int connections) : path_(std::move(path)) {
  auto first = std::make_unique<Database>(path_);
  migrate(*first);
  idle_.push_back(std::move(first));
  for (int i = 1; i < connections; ++i) idle_.push_back(std::make_unique<Database>(path_));
}

SqliteStore::Lease SqliteStore::connection() {
  std::unique_lock lock(mutex_);
  available_.wait(lock, [&] { return !idle_.empty(); });
  auto db = std::move(idle_.back());
  idle_.pop_back();
  return Lease(*this, std::move(db));
}

SkillStore::CreatedDemo SqliteStore::create_demo(const RecordingRow& rec, const std::string& name,
                                                 const std::optional<LearnTarget>& learn) {
  auto db = connection();
  Transaction tx(*db);
  db->prepare("INSERT INTO recordings (sha256, size, format) VALUES (?, ?, ?) ON CONFLICT(sha256) DO NOTHING")
      .bind(1, rec.sha256)
      .bind(2, rec.size)
      .bind(3, rec.format)
      .run();
  db->prepare("INSERT INTO demos (name, recording_sha256, format, status) VALUES (?, ?, ?, 'queued')")
      .bind(1, name)
      .bind(2, rec.sha256)
      .bind(3, rec.format)
      .run();
  const std::int64_t demo_id = db->last_insert_id();
  db->prepare("INSERT INTO jobs (kind, demo_id, state, library, skill, params) VALUES ('extract', ?, 'queued', ?, ?, ?)")
      .bind(1, demo_id)
      .bind(2, learn ? std::optional(learn->library) : std::nullopt)
      .bind(3, learn ? std::optional(learn->skill) : std::nullopt)
      .bind(4, learn ? std::optional(learn->params) : std::nullopt)
      .run();
  const std::int64_t job_id = db->last_insert_id();
  tx.commit();
  CreatedDemo out;
  auto st = db->prepare(std::string("SELECT ") + rows::kDemoColumns + " FROM demos WHERE id = ?");
  st.bind(1, demo_id);
  st.step();
  out.demo = rows::demo(st);
  out.job = load_job(*db, job_id);
  return out;
}

DemoRow SqliteStore::demo(std::int64_t id) {
  auto db = connection();
  auto st = db->prepare(std::string("SELECT ") + rows::kDemoColumns + " FROM demos WHERE id = ?");
  st.bind(1, id);
  if (!st.step()) throw NotFound("demo " + std::to_string(id) + " does not exist");
  return rows::demo(st);
}

std::optional<SkillStore::CreatedDemo> SqliteStore::find_upload(const RecordingRow& recording, const std::string& name,
                                                                const std::optional<LearnTarget>& learn) {
  auto db = connection();
  // IS compares NULL as a value: an upload without a learn target matches only another one.
  auto st = db->prepare(
      "SELECT d.id, j.id FROM demos d JOIN jobs j ON j.demo_id = d.id AND j.kind = 'extract'"
      " WHERE d.recording_sha256 = ? AND d.format = ? AND d.name = ? AND d.status != 'failed' AND j.library IS ?"
      " AND j.skill IS ? AND j.params IS ? ORDER BY d.id DESC LIMIT 1");
  st.bind(1, recording.sha256).bind(2, recording.format).bind(3, name);
  st.bind(4, learn ? std::optional(learn->library) : std::nullopt);
  st.bind(5, learn ? std::optional(learn->skill) : std::nullopt);
  st.bind(6, learn ? std::optional(learn->params) : std::nullopt);
  if (!st.step()) return std::nullopt;
  const std::int64_t demo_id = st.integer(0), job_id = st.integer(1);
  return CreatedDemo{demo(demo_id), load_job(*db, job_id)};
}

std::vector<DemoRow> SqliteStore::demos(std::int64_t limit, std::int64_t after_id) {
  auto db = connection();
  auto st = db->prepare(std::string("SELECT ") + rows::kDemoColumns +
                        " FROM demos WHERE id > ? ORDER BY id LIMIT ?");
  st.bind(1, after_id).bind(2, limit);
  std::vector<DemoRow> out;
  while (st.step()) out.push_back(rows::demo(st));
  return out;
}

void SqliteStore::delete_demo(std::int64_t id) {
  auto db = connection();
  Transaction tx(*db);
  {
    auto st = db->prepare("SELECT 1 FROM demos WHERE id = ?");
    st.bind(1, id);
    if (!st.step()) throw NotFound("demo " + std::to_string(id) + " does not exist");
  }
  auto uses = db->prepare("SELECT library, skill, number FROM versions WHERE demo_id = ? ORDER BY library, skill, number LIMIT 1");
  uses.bind(1, id);
  if (uses.step())
    throw Conflict("demo " + std::to_string(id) + " is the lineage of skill version " + uses.text(0) +
                   "/" + uses.text(1) + " v" + std::to_string(uses.integer(2)) +
                   "; delete the library (or that skill) first");
  db->prepare("DELETE FROM demos WHERE id = ?").bind(1, id).run();
  tx.commit();
}

bool SqliteStore::recording_in_use(const std::string& sha256) {
  auto db = connection();
  auto st = db->prepare("SELECT 1 FROM demos WHERE recording_sha256 = ? LIMIT 1");
  st.bind(1, sha256);
  return st.step();
}

std::optional<JobRow> SqliteStore::claim_job(const Claimant& by) {
  auto db = connection();
  Transaction tx(*db);
  auto st = db->prepare(std::string("UPDATE jobs SET state = 'running', attempts = attempts + 1, lease_owner = ?1, "
                                    "lease_until = strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?2), updated_at = ") +
                        kNow + " WHERE id = (SELECT id FROM jobs WHERE state = 'queued' OR (state = 'running' AND lease_until < " +
                        kNow + ") ORDER BY id LIMIT 1) RETURNING " + rows::kJobColumns);
  st.bind(1, by.id).bind(2, lease_modifier(by));
  if (!st.step()) return std::nullopt;
  JobRow job = rows::job(st);
  st.reset();
  if (job.kind == JobKind::extract)
    db->prepare(std::string("UPDATE demos SET status = 'running', updated_at = ") + kNow + " WHERE id = ?")
        .bind(1, job.demo_id)
        .run();
  tx.commit();
  return job;
}

bool SqliteStore::retry_job(const Claimant& by, std::int64_t job_id) {
  auto db = connection();
  Transaction tx(*db);
  const JobRow job = load_job(*db, job_id);
  require_lease(*db, job_id, by);
  auto st = db->prepare(std::string("UPDATE jobs SET worker_kills = worker_kills + 1, lease_owner = NULL, lease_until = NULL, "
                                    "state = CASE WHEN worker_kills + 1 >= ?1 THEN 'failed' ELSE 'queued' END, "
                                    "error = CASE WHEN worker_kills + 1 >= ?1 THEN ") + rows::kGivenUpError +
                        " ELSE error END, updated_at = " + kNow + " WHERE id = ?2 RETURNING state, error");
  st.bind(1, by.max_attempts).bind(2, job_id);
  st.step();
  const bool again = st.text(0) == "queued";
  const std::optional<std::string> error = again ? std::nullopt : std::optional(st.text(1));
  st.reset();
  if (job.kind == JobKind::extract) {
    auto demo = db->prepare(std::string("UPDATE demos SET status = ?, error = ?, updated_at = ") + kNow + " WHERE id = ?");
    demo.bind(1, again ? "queued" : "failed");
    if (error) demo.bind(2, *error);
    else demo.bind_null(2);
    demo.bind(3, job.demo_id).run();
  }
  tx.commit();
  return again;
}

int SqliteStore::renew_leases(const Claimant& by) {
  auto db = connection();
  db->prepare("UPDATE jobs SET lease_until = strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?1) WHERE state = 'running' AND lease_owner = ?2")
      .bind(1, lease_modifier(by))
      .bind(2, by.id)
      .run();
  return db->changes();
}

JobRow SqliteStore::job(std::int64_t id) {
  auto db = connection();
  return load_job(*db, id);
}

std::vector<JobRow> SqliteStore::jobs(const JobFilter& filter, std::int64_t limit, std::int64_t after_id) {
  auto db = connection();
  // Every filter a bound parameter; NULL matches all.
  auto st = db->prepare(std::string("SELECT ") + rows::kJobColumns +
                        " FROM jobs WHERE id > ? AND (?2 IS NULL OR state = ?2) AND (?3 IS NULL OR kind = ?3)"
                        " AND (?4 IS NULL OR demo_id = ?4) ORDER BY id LIMIT ?5");
  st.bind(1, after_id);
  if (filter.state) st.bind(2, to_string(*filter.state));
  else st.bind_null(2);
  if (filter.kind) st.bind(3, to_string(*filter.kind));
  else st.bind_null(3);
  st.bind(4, filter.demo_id).bind(5, limit);
  std::vector<JobRow> out;
  while (st.step()) out.push_back(rows::job(st));
  return out;
}

JobRow SqliteStore::enqueue_learn(std::int64_t demo_id, const LearnTarget& target) {
  auto db = connection();
  Transaction tx(*db);
  JobRow j = insert_learn_job(*db, demo_id, target);
  tx.commit();
  return j;
}

void SqliteStore::set_progress(std::int64_t demo_id, std::int64_t done, std::int64_t total) {
  auto db = connection();
  db->prepare(std::string("UPDATE demos SET frames_done = ?, frames_total = ?, updated_at = ") + kNow + " WHERE id = ?")
      .bind(1, done)
      .bind(2, total)
      .bind(3, demo_id)
      .run();
}

std::optional<JobRow> SqliteStore::finish_extraction(const Claimant& by, std::int64_t job_id, const std::string& kind,
                                                     const std::string& content, const std::string& report) {
  auto db = connection();
  Transaction tx(*db);
  const JobRow job = load_job(*db, job_id);
  require_lease(*db, job_id, by);
  db->prepare(std::string("UPDATE demos SET status = 'done', content_kind = ?, content = ?, report = ?, "
                          "error = NULL, updated_at = ") + kNow + " WHERE id = ?")
      .bind(1, kind)
      .bind(2, content)
      .bind(3, report)
      .bind(4, job.demo_id)
      .run();
  db->prepare(std::string("UPDATE jobs SET state = 'done', error = NULL, lease_until = NULL, updated_at = ") + kNow + " WHERE id = ?")
      .bind(1, job_id)
      .run();
  std::optional<JobRow> learn;
  if (job.library && job.skill) {
    learn = insert_learn_job(*db, job.demo_id, {*job.library, *job.skill, job.params.value_or("{}")});
    db->prepare("UPDATE jobs SET next_job = ? WHERE id = ?").bind(1, learn->id).bind(2, job_id).run();
  }
  tx.commit();
  return learn;
}

void SqliteStore::fail_job(const Claimant& by, std::int64_t job_id, const std::string& error_json) {
  auto db = connection();
  Transaction tx(*db);
  const JobRow job = load_job(*db, job_id);
  require_lease(*db, job_id, by);
  db->prepare(std::string("UPDATE jobs SET state = 'failed', error = ?, lease_until = NULL, updated_at = ") + kNow + " WHERE id = ?")
      .bind(1, error_json)
      .bind(2, job_id)
      .run();
  if (job.kind == JobKind::extract)
    db->prepare(std::string("UPDATE demos SET status = 'failed', error = ?, updated_at = ") + kNow + " WHERE id = ?")
        .bind(1, error_json)
        .bind(2, job.demo_id)
        .run();
  tx.commit();
}

JobRow SqliteStore::cancel_job(std::int64_t job_id, const std::string& error_json) {
  auto db = connection();
  Transaction tx(*db);
  const JobRow job = load_job(*db, job_id);  // NotFound
  // Only while queued: the same row claim_job updates, in one statement, so one of them wins.
  db->prepare(std::string("UPDATE jobs SET state = 'failed', error = ?, updated_at = ") + kNow +
              " WHERE id = ? AND state = 'queued'")
      .bind(1, error_json)
      .bind(2, job_id)
      .run();
  if (db->changes() == 0)
    throw Conflict("job " + std::to_string(job_id) + " is " + to_string(job.state) +
                   (job.state == Status::running ? ": a running job finishes (it cannot be stopped halfway)" : ": it has ended"));
  if (job.kind == JobKind::extract)
    db->prepare(std::string("UPDATE demos SET status = 'failed', error = ?, updated_at = ") + kNow + " WHERE id = ?")
        .bind(1, error_json)
        .bind(2, job.demo_id)
        .run();
  JobRow cancelled = load_job(*db, job_id);
  tx.commit();
  return cancelled;
}

VersionRow SqliteStore::finish_learning(const Claimant& by, std::int64_t job_id, const NewVersion& v) {
  auto db = connection();
  Transaction tx(*db);
  const JobRow job = load_job(*db, job_id);
  require_lease(*db, job_id, by);
  if (!job.library || !job.skill) throw Conflict("job " + std::to_string(job_id) + " is not a learn job");
  const std::string& lib = *job.library;
  const std::string& skill = *job.skill;
  {
    auto st = db->prepare("SELECT 1 FROM libraries WHERE name = ?");
    st.bind(1, lib);
    if (!st.step()) throw NotFound("library '" + lib + "' does not exist");
  }
  db->prepare("INSERT INTO skills (library, name) VALUES (?, ?) ON CONFLICT DO NOTHING").bind(1, lib).bind(2, skill).run();
  std::int64_t number = 0;
  {
    auto existing = db->prepare("SELECT number FROM versions WHERE library = ? AND skill = ? AND demo_id = ? AND params_digest = ?");
    existing.bind(1, lib).bind(2, skill).bind(3, v.demo_id).bind(4, v.params_digest);
    if (existing.step()) number = existing.integer(0);
  }
  if (number == 0) {
    auto next = db->prepare("SELECT COALESCE(MAX(number), 0) + 1 FROM versions WHERE library = ? AND skill = ?");
    next.bind(1, lib).bind(2, skill);
    next.step();
    number = next.integer(0);
    db->prepare("INSERT INTO versions (library, skill, number, demo_id, params, params_digest, skill_json, digest, quality, lineage) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .bind(1, lib).bind(2, skill).bind(3, number).bind(4, v.demo_id).bind(5, v.params)
        .bind(6, v.params_digest).bind(7, v.skill_json).bind(8, v.digest).bind(9, v.quality).bind(10, v.lineage)
        .run();
  }
  db->prepare(std::string("UPDATE jobs SET state = 'done', result_version = ?, error = NULL, lease_until = NULL, updated_at = ") + kNow + " WHERE id = ?")
      .bind(1, number)
      .bind(2, job_id)
      .run();
  auto st = db->prepare(std::string("SELECT ") + rows::kVersionColumns + " FROM versions WHERE library = ? AND skill = ? AND number = ?");
  st.bind(1, lib).bind(2, skill).bind(3, number);
  st.step();
  VersionRow out = rows::version(st);
  st.reset();
  tx.commit();
  return out;
}

int SqliteStore::requeue_interrupted() {
  auto db = connection();
  Transaction tx(*db);
  db->exec("UPDATE demos SET status = 'queued' WHERE status = 'running'");
  db->exec("UPDATE jobs SET state = 'queued', lease_owner = NULL, lease_until = NULL WHERE state = 'running'");
  const int n = db->changes();
  tx.commit();
  return n;
}

std::map<std::string, std::int64_t> SqliteStore::job_counts() {
  auto db = connection();
  std::map<std::string, std::int64_t> out = {{"queued", 0}, {"running", 0}, {"done", 0}, {"failed", 0}};
  auto st = db->prepare("SELECT state, COUNT(*) FROM jobs GROUP BY state");
  while (st.step()) out[st.text(0)] = st.integer(1);
  return out;
}

std::int64_t SqliteStore::database_bytes() {
  auto db = connection();
  auto st = db->prepare("SELECT page_count * page_size FROM pragma_page_count(), pragma_page_size()");
  st.step();
  return st.integer(0);
}

std::string SqliteStore::integrity_check() {
  auto db = connection();
  auto st = db->prepare("PRAGMA integrity_check");
  st.step();
  return st.text(0);
}

}  // namespace mimic::storage
