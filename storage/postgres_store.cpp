// PgStore: the connection pool, recordings, demos and jobs. The SQL is the SQLite backend's
// (storage/sqlite_store.cpp) in PostgreSQL's dialect: $n parameters, IS NOT DISTINCT FROM for
// NULL-safe equality, and a queued job claimed with FOR UPDATE SKIP LOCKED, so instances sharing
// the database never claim the same job.
#include "storage/postgres_store.hpp"

#include "storage/postgres_store_internal.hpp"

namespace mimic::storage {
namespace pg {

DemoRow demo(const PgRows& r, int i) {
  DemoRow d;
  d.id = r.integer(i, 0);
  d.name = r.text(i, 1);
  d.recording_sha256 = r.text(i, 2);
  d.format = r.text(i, 3);
  d.status = parse_status(r.text(i, 4));
  d.frames_done = r.integer(i, 5);
  d.frames_total = r.integer(i, 6);
  d.report = r.optional_text(i, 7);
  d.error = r.optional_text(i, 8);
  d.content_kind = r.optional_text(i, 9);
  d.content = r.optional_text(i, 10);
  d.created_at = r.text(i, 11);
  d.updated_at = r.text(i, 12);
  return d;
}

JobRow job(const PgRows& r, int i) {
  JobRow j;
  j.id = r.integer(i, 0);
  j.kind = r.text(i, 1) == "extract" ? JobKind::extract : JobKind::learn;
  j.demo_id = r.integer(i, 2);
  j.state = parse_status(r.text(i, 3));
  j.library = r.optional_text(i, 4);
  j.skill = r.optional_text(i, 5);
  j.params = r.optional_text(i, 6);
  j.result_version = r.optional_integer(i, 7);
  j.error = r.optional_text(i, 8);
  j.attempts = r.integer(i, 9);
  j.created_at = r.text(i, 10);
  j.updated_at = r.text(i, 11);
  j.next_job = r.optional_integer(i, 12);
  j.lease_owner = r.optional_text(i, 13);
  j.lease_until = r.optional_text(i, 14);
  return j;
}

VersionRow version(const PgRows& r, int i) {
  VersionRow v;
  v.library = r.text(i, 0);
  v.skill = r.text(i, 1);
  v.number = r.integer(i, 2);
  v.demo_id = r.optional_integer(i, 3);
  v.params = r.text(i, 4);
  v.params_digest = r.text(i, 5);
  v.skill_json = r.text(i, 6);
  v.digest = r.text(i, 7);
  v.quality = r.text(i, 8);
  v.lineage = r.text(i, 9);
  v.created_at = r.text(i, 10);
  v.description = r.text(i, 11);
  v.tags = r.text(i, 12);
  v.archived = r.integer(i, 13) != 0;
  return v;
}

std::string lease_until(int n) {
  return "to_char((now() + make_interval(secs => $" + std::to_string(n) +
         "::double precision)) AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')";
}

std::optional<std::int64_t> limit_of(std::int64_t limit) {
  return limit < 0 ? std::nullopt : std::optional(limit);  // LIMIT NULL: all
}

}  // namespace pg

namespace {

const std::string kNow = pg::kNow;

JobRow load_job(PgConnection& c, std::int64_t id) {
  auto r = c.query(std::string("SELECT ") + rows::kJobColumns + " FROM jobs WHERE id = $1", {id});
  if (r.empty()) throw NotFound("job " + std::to_string(id) + " does not exist");
  return pg::job(r, 0);
}

DemoRow load_demo(PgConnection& c, std::int64_t id) {
  auto r = c.query(std::string("SELECT ") + rows::kDemoColumns + " FROM demos WHERE id = $1", {id});
  if (r.empty()) throw NotFound("demo " + std::to_string(id) + " does not exist");
  return pg::demo(r, 0);
}

// Finishing a job is for the instance that holds its lease (the row locked until the commit).
void require_lease(PgConnection& c, std::int64_t job_id, const Claimant& by) {
  if (c.query("SELECT 1 FROM jobs WHERE id = $1 AND state = 'running' AND lease_owner = $2 FOR UPDATE", {job_id, by.id}).empty())
    throw Conflict("job " + std::to_string(job_id) + " is no longer held by " + by.id +
                   " (its lease ran out and another instance claimed it, or it ended)");
}

std::string seconds(double s) { return std::to_string(s); }

JobRow insert_learn_job(PgConnection& c, std::int64_t demo_id, const LearnTarget& t) {
  auto r = c.query(std::string("INSERT INTO jobs (kind, demo_id, state, library, skill, params) VALUES "
                               "('learn', $1, 'queued', $2, $3, $4) RETURNING ") + rows::kJobColumns,
                   {demo_id, t.library, t.skill, t.params});
  return pg::job(r, 0);
}

std::optional<std::string> learn_field(const std::optional<LearnTarget>& learn, std::string LearnTarget::*field) {
  return learn ? std::optional((*learn).*field) : std::nullopt;
}

}  // namespace

PgStore::PgStore(std::string url, int connections) : url_(std::move(url)), max_open_(std::max(connections, 1)) {
  auto first = std::make_unique<PgConnection>(url_);
  migrate_postgres(*first);
  idle_.push_back(std::move(first));
  open_ = 1;
  resolutions_ = std::make_unique<PgResolutions>(url_);  // after the migration that adds its triggers
}

PgStore::Lease PgStore::connection() {
  std::unique_ptr<PgConnection> c;
  {
    std::unique_lock lock(mutex_);
    // Connections open as they are needed, up to the limit: an idle server holds one.
    available_.wait(lock, [&] { return !idle_.empty() || open_ < max_open_; });
    if (!idle_.empty()) {
      c = std::move(idle_.back());
      idle_.pop_back();
    } else {
      ++open_;
    }
  }
  try {
    if (!c) c = std::make_unique<PgConnection>(url_);
    c->reset_if_broken();
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (c) idle_.push_back(std::move(c));
    else --open_;
    available_.notify_one();
    throw;
  }
  return Lease(*this, std::move(c));
}

SkillStore::CreatedDemo PgStore::create_demo(const RecordingRow& rec, const std::string& name,
                                             const std::optional<LearnTarget>& learn) {
  auto c = connection();
  PgTransaction tx(*c);
  c->query("INSERT INTO recordings (sha256, size, format) VALUES ($1, $2, $3) ON CONFLICT (sha256) DO NOTHING",
           {rec.sha256, rec.size, rec.format});
  auto d = c->query(std::string("INSERT INTO demos (name, recording_sha256, format, status) VALUES ($1, $2, $3, 'queued') "
                                "RETURNING ") + rows::kDemoColumns,
                    {name, rec.sha256, rec.format});
  CreatedDemo out;
  out.demo = pg::demo(d, 0);
  auto j = c->query(std::string("INSERT INTO jobs (kind, demo_id, state, library, skill, params) VALUES "
                                "('extract', $1, 'queued', $2, $3, $4) RETURNING ") + rows::kJobColumns,
                    {out.demo.id, learn_field(learn, &LearnTarget::library), learn_field(learn, &LearnTarget::skill),
                     learn_field(learn, &LearnTarget::params)});
  out.job = pg::job(j, 0);
  tx.commit();
  return out;
}

DemoRow PgStore::demo(std::int64_t id) {
  auto c = connection();
  return load_demo(*c, id);
}

std::optional<SkillStore::CreatedDemo> PgStore::find_upload(const RecordingRow& recording, const std::string& name,
                                                            const std::optional<LearnTarget>& learn) {
  auto c = connection();
  // IS NOT DISTINCT FROM compares NULL as a value: an upload without a learn target matches only another one.
  auto r = c->query(
      "SELECT d.id, j.id FROM demos d JOIN jobs j ON j.demo_id = d.id AND j.kind = 'extract'"
      " WHERE d.recording_sha256 = $1 AND d.format = $2 AND d.name = $3 AND d.status != 'failed'"
      " AND j.library IS NOT DISTINCT FROM $4::text AND j.skill IS NOT DISTINCT FROM $5::text"
      " AND j.params IS NOT DISTINCT FROM $6::text ORDER BY d.id DESC LIMIT 1",
      {recording.sha256, recording.format, name, learn_field(learn, &LearnTarget::library),
       learn_field(learn, &LearnTarget::skill), learn_field(learn, &LearnTarget::params)});
  if (r.empty()) return std::nullopt;
  return CreatedDemo{load_demo(*c, r.integer(0, 0)), load_job(*c, r.integer(0, 1))};
}

std::vector<DemoRow> PgStore::demos(std::int64_t limit, std::int64_t after_id) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kDemoColumns + " FROM demos WHERE id > $1 ORDER BY id LIMIT $2",
                    {after_id, pg::limit_of(limit)});
  std::vector<DemoRow> out;
  for (int i = 0; i < r.size(); ++i) out.push_back(pg::demo(r, i));
  return out;
}

void PgStore::delete_demo(std::int64_t id) {
  auto c = connection();
  PgTransaction tx(*c);
  if (c->query("SELECT 1 FROM demos WHERE id = $1 FOR UPDATE", {id}).empty())
    throw NotFound("demo " + std::to_string(id) + " does not exist");
  auto uses = c->query("SELECT library, skill, number FROM versions WHERE demo_id = $1 ORDER BY library, skill, number LIMIT 1", {id});
  if (!uses.empty())
    throw Conflict("demo " + std::to_string(id) + " is the lineage of skill version " + uses.text(0, 0) + "/" +
                   uses.text(0, 1) + " v" + std::to_string(uses.integer(0, 2)) +
                   "; delete the library (or that skill) first");
  c->query("DELETE FROM demos WHERE id = $1", {id});
  tx.commit();
}

bool PgStore::recording_in_use(const std::string& sha256) {
  auto c = connection();
  return !c->query("SELECT 1 FROM demos WHERE recording_sha256 = $1 LIMIT 1", {sha256}).empty();
}

std::optional<JobRow> PgStore::claim_job(const Claimant& by) {
  auto c = connection();
  PgTransaction tx(*c);
  auto r = c->query("UPDATE jobs SET state = 'running', attempts = attempts + 1, lease_owner = $1, lease_until = " +
                        pg::lease_until(2) + ", updated_at = " + kNow +
                        " WHERE id = (SELECT id FROM jobs WHERE state = 'queued' OR (state = 'running' AND lease_until < " +
                        kNow + ") ORDER BY id LIMIT 1 FOR UPDATE SKIP LOCKED) RETURNING " + rows::kJobColumns,
                    {by.id, seconds(by.lease_seconds)});
  if (r.empty()) return std::nullopt;
  JobRow job = pg::job(r, 0);
  if (job.kind == JobKind::extract)
    c->query("UPDATE demos SET status = 'running', updated_at = " + kNow + " WHERE id = $1", {job.demo_id});
  tx.commit();
  return job;
}

bool PgStore::retry_job(const Claimant& by, std::int64_t job_id) {
  auto c = connection();
  PgTransaction tx(*c);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, job_id, by);
  auto r = c->query(std::string("UPDATE jobs SET worker_kills = worker_kills + 1, lease_owner = NULL, lease_until = NULL, "
                                "state = CASE WHEN worker_kills + 1 >= $1 THEN 'failed' ELSE 'queued' END, "
                                "error = CASE WHEN worker_kills + 1 >= $1 THEN ") + rows::kGivenUpError +
                        " ELSE error END, updated_at = " + kNow + " WHERE id = $2 RETURNING state, error",
                    {by.max_attempts, job_id});
  const bool again = r.text(0, 0) == "queued";
  if (job.kind == JobKind::extract) {
    if (again)
      c->query("UPDATE demos SET status = 'queued', updated_at = " + kNow + " WHERE id = $1", {job.demo_id});
    else
      c->query("UPDATE demos SET status = 'failed', error = $1, updated_at = " + kNow + " WHERE id = $2", {r.text(0, 1), job.demo_id});
  }
  tx.commit();
  return again;
}

int PgStore::renew_leases(const Claimant& by) {
  auto c = connection();
  return static_cast<int>(c->query("UPDATE jobs SET lease_until = " + pg::lease_until(1) +
                                       " WHERE state = 'running' AND lease_owner = $2",
                                   {seconds(by.lease_seconds), by.id})
                              .affected());
}

JobRow PgStore::job(std::int64_t id) {
  auto c = connection();
  return load_job(*c, id);
}

std::vector<JobRow> PgStore::jobs(const JobFilter& filter, std::int64_t limit, std::int64_t after_id) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kJobColumns +
                        " FROM jobs WHERE id > $1 AND ($2::text IS NULL OR state = $2) AND ($3::text IS NULL OR kind = $3)"
                        " AND ($4::bigint IS NULL OR demo_id = $4) ORDER BY id LIMIT $5",
                    {after_id, filter.state ? PgArg(to_string(*filter.state)) : PgArg(std::nullopt),
                     filter.kind ? PgArg(to_string(*filter.kind)) : PgArg(std::nullopt), filter.demo_id,
                     pg::limit_of(limit)});
  std::vector<JobRow> out;
  for (int i = 0; i < r.size(); ++i) out.push_back(pg::job(r, i));
  return out;
}

JobRow PgStore::enqueue_learn(std::int64_t demo_id, const LearnTarget& target) {
  auto c = connection();
  return insert_learn_job(*c, demo_id, target);
}

void PgStore::set_progress(std::int64_t demo_id, std::int64_t done, std::int64_t total) {
  auto c = connection();
  c->query("UPDATE demos SET frames_done = $1, frames_total = $2, updated_at = " + kNow + " WHERE id = $3",
           {done, total, demo_id});
}

std::optional<JobRow> PgStore::finish_extraction(const Claimant& by, std::int64_t job_id, const std::string& kind,
                                                 const std::string& content, const std::string& report) {
  auto c = connection();
  PgTransaction tx(*c);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, job_id, by);
  c->query("UPDATE demos SET status = 'done', content_kind = $1, content = $2, report = $3, error = NULL, updated_at = " +
               kNow + " WHERE id = $4",
           {kind, content, report, job.demo_id});
  c->query("UPDATE jobs SET state = 'done', error = NULL, lease_until = NULL, updated_at = " + kNow + " WHERE id = $1", {job_id});
  std::optional<JobRow> learn;
  if (job.library && job.skill) {
    learn = insert_learn_job(*c, job.demo_id, {*job.library, *job.skill, job.params.value_or("{}")});
    c->query("UPDATE jobs SET next_job = $1 WHERE id = $2", {learn->id, job_id});
  }
  tx.commit();
  return learn;
}

void PgStore::fail_job(const Claimant& by, std::int64_t job_id, const std::string& error_json) {
  auto c = connection();
  PgTransaction tx(*c);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, job_id, by);
  c->query("UPDATE jobs SET state = 'failed', error = $1, lease_until = NULL, updated_at = " + kNow + " WHERE id = $2",
           {error_json, job_id});
  if (job.kind == JobKind::extract)
    c->query("UPDATE demos SET status = 'failed', error = $1, updated_at = " + kNow + " WHERE id = $2",
             {error_json, job.demo_id});
  tx.commit();
}

JobRow PgStore::cancel_job(std::int64_t job_id, const std::string& error_json) {
  auto c = connection();
  PgTransaction tx(*c);
  const JobRow job = load_job(*c, job_id);  // NotFound
  // Only while queued: the row claim_job locks and updates, so one of the two wins.
  auto r = c->query("UPDATE jobs SET state = 'failed', error = $1, updated_at = " + kNow +
                        " WHERE id = $2 AND state = 'queued' RETURNING " + rows::kJobColumns,
                    {error_json, job_id});
  if (r.empty())
    throw Conflict("job " + std::to_string(job_id) + " is " + to_string(job.state) +
                   (job.state == Status::running ? ": a running job finishes (it cannot be stopped halfway)" : ": it has ended"));
  if (job.kind == JobKind::extract)
    c->query("UPDATE demos SET status = 'failed', error = $1, updated_at = " + kNow + " WHERE id = $2",
             {error_json, job.demo_id});
  tx.commit();
  return pg::job(r, 0);
}

VersionRow PgStore::finish_learning(const Claimant& by, std::int64_t job_id, const NewVersion& v) {
  const auto forget = changing_resolutions();  // a new latest version
  auto c = connection();
  PgTransaction tx(*c);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, job_id, by);
  if (!job.library || !job.skill) throw Conflict("job " + std::to_string(job_id) + " is not a learn job");
  const std::string& lib = *job.library;
  const std::string& skill = *job.skill;
  if (c->query("SELECT 1 FROM libraries WHERE name = $1", {lib}).empty())
    throw NotFound("library '" + lib + "' does not exist");
  c->query("INSERT INTO skills (library, name) VALUES ($1, $2) ON CONFLICT DO NOTHING", {lib, skill});
  // The skill's row locked: instances learning versions of one skill at once take turns here,
  // so each gets its own number.
  c->query("SELECT 1 FROM skills WHERE library = $1 AND name = $2 FOR UPDATE", {lib, skill});
  std::int64_t number = 0;
  if (auto e = c->query("SELECT number FROM versions WHERE library = $1 AND skill = $2 AND demo_id = $3 AND params_digest = $4",
                        {lib, skill, v.demo_id, v.params_digest});
      !e.empty())
    number = e.integer(0, 0);
  if (number == 0) {
    number = c->query("SELECT COALESCE(MAX(number), 0) + 1 FROM versions WHERE library = $1 AND skill = $2", {lib, skill})
                 .integer(0, 0);
    c->query("INSERT INTO versions (library, skill, number, demo_id, params, params_digest, skill_json, digest, quality, lineage) "
             "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)",
             {lib, skill, number, v.demo_id, v.params, v.params_digest, v.skill_json, v.digest, v.quality, v.lineage});
  }
  c->query("UPDATE jobs SET state = 'done', result_version = $1, error = NULL, lease_until = NULL, updated_at = " + kNow +
               " WHERE id = $2",
           {number, job_id});
  auto r = c->query(std::string("SELECT ") + rows::kVersionColumns +
                        " FROM versions WHERE library = $1 AND skill = $2 AND number = $3",
                    {lib, skill, number});
  VersionRow out = pg::version(r, 0);
  tx.commit();
  return out;
}

int PgStore::requeue_interrupted() {
  // Only jobs no live instance holds: other instances on this database keep theirs.
  auto c = connection();
  PgTransaction tx(*c);
  auto r = c->query("UPDATE jobs SET state = 'queued', lease_owner = NULL, lease_until = NULL WHERE state = 'running' AND "
                    "(lease_until IS NULL OR lease_until < " + kNow + ") RETURNING kind, demo_id");
  for (int i = 0; i < r.size(); ++i)
    if (r.text(i, 0) == "extract") c->query("UPDATE demos SET status = 'queued' WHERE id = $1", {r.integer(i, 1)});
  tx.commit();
  return r.size();
}

std::map<std::string, std::int64_t> PgStore::job_counts() {
  auto c = connection();
  std::map<std::string, std::int64_t> out = {{"queued", 0}, {"running", 0}, {"done", 0}, {"failed", 0}};
  auto r = c->query("SELECT state, COUNT(*) FROM jobs GROUP BY state");
  for (int i = 0; i < r.size(); ++i) out[r.text(i, 0)] = r.integer(i, 1);
  return out;
}

std::int64_t PgStore::database_bytes() {
  auto c = connection();
  return c->query("SELECT pg_database_size(current_database())").integer(0, 0);
}

}  // namespace mimic::storage
