// SqlStore: the connection pool, recordings, demos and jobs.
#include "storage/sql/sql_store.hpp"

#include <algorithm>

#include "storage/sql/migrations.hpp"
#include "storage/sql/sql_store_internal.hpp"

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

namespace {

JobRow load_job(SqlConnection& c, std::int64_t id) {
  auto r = c.query(std::string("SELECT ") + rows::kJob.columns + " FROM jobs WHERE id = $1", {id});
  if (r.empty()) throw NotFound("job " + std::to_string(id) + " does not exist");
  return rows::job(r, 0);
}

DemoRow load_demo(SqlConnection& c, std::int64_t id) {
  auto r = c.query(std::string("SELECT ") + rows::kDemo.columns + " FROM demos WHERE id = $1", {id});
  if (r.empty()) throw NotFound("demo " + std::to_string(id) + " does not exist");
  return rows::demo(r, 0);
}

// Finishing a job is for the instance that holds its lease (checked in the same transaction,
// the row locked until the commit where rows are locked).
void require_lease(SqlConnection& c, const SqlDialect& d, std::int64_t job_id, const Claimant& by) {
  if (c.query(std::string("SELECT 1 FROM jobs WHERE id = $1 AND state = 'running' AND lease_owner = $2") + d.lock_rows,
              {job_id, by.id})
          .empty())
    throw Conflict("job " + std::to_string(job_id) + " is no longer held by " + by.id +
                   " (its lease ran out and another instance claimed it, or it ended)");
}

JobRow insert_learn_job(SqlConnection& c, std::int64_t demo_id, const LearnTarget& t) {
  auto r = c.query(std::string("INSERT INTO jobs (kind, demo_id, state, library, skill, params, demo_set) VALUES "
                               "('learn', $1, 'queued', $2, $3, $4, $5) RETURNING ") + rows::kJob.columns,
                   {demo_id, t.library, t.skill, t.params, t.demo_set});
  return rows::job(r, 0);
}

std::optional<std::string> learn_field(const std::optional<LearnTarget>& learn, std::string LearnTarget::*field) {
  return learn ? std::optional((*learn).*field) : std::nullopt;
}

}  // namespace

SqlStore::SqlStore(const SqlDialect& dialect, Connect connect, int connections)
    : d_(dialect), connect_(std::move(connect)), max_open_(std::max(connections, 1)) {
  auto first = connect_();
  migrate(*first, d_);
  idle_.push_back(std::move(first));
  open_ = 1;
}

SqlStore::Lease SqlStore::connection() {
  std::unique_ptr<SqlConnection> c;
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
    if (!c) c = connect_();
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

SkillStore::CreatedDemo SqlStore::create_demo(const RecordingRow& rec, const std::string& name,
                                              const std::optional<LearnTarget>& learn) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  c->query("INSERT INTO recordings (sha256, size, format) VALUES ($1, $2, $3) ON CONFLICT (sha256) DO NOTHING",
           {rec.sha256, rec.size, rec.format});
  auto d = c->query(std::string("INSERT INTO demos (name, recording_sha256, format, status) VALUES ($1, $2, $3, 'queued') "
                                "RETURNING ") + rows::kDemo.columns,
                    {name, rec.sha256, rec.format});
  CreatedDemo out;
  out.demo = rows::demo(d, 0);
  auto j = c->query(std::string("INSERT INTO jobs (kind, demo_id, state, library, skill, params) VALUES "
                                "('extract', $1, 'queued', $2, $3, $4) RETURNING ") + rows::kJob.columns,
                    {out.demo.id, learn_field(learn, &LearnTarget::library), learn_field(learn, &LearnTarget::skill),
                     learn_field(learn, &LearnTarget::params)});
  out.job = rows::job(j, 0);
  tx.commit();
  return out;
}

DemoRow SqlStore::demo(std::int64_t id) {
  auto c = connection();
  return load_demo(*c, id);
}

std::optional<SkillStore::CreatedDemo> SqlStore::find_upload(const RecordingRow& recording, const std::string& name,
                                                             const std::optional<LearnTarget>& learn) {
  auto c = connection();
  // IS NOT DISTINCT FROM compares NULL as a value: an upload without a learn target matches only another one.
  auto r = c->query(
      "SELECT d.id, j.id FROM demos d JOIN jobs j ON j.demo_id = d.id AND j.kind = 'extract'"
      " WHERE d.recording_sha256 = $1 AND d.format = $2 AND d.name = $3 AND d.status != 'failed'"
      " AND j.library IS NOT DISTINCT FROM CAST($4 AS TEXT) AND j.skill IS NOT DISTINCT FROM CAST($5 AS TEXT)"
      " AND j.params IS NOT DISTINCT FROM CAST($6 AS TEXT) ORDER BY d.id DESC LIMIT 1",
      {recording.sha256, recording.format, name, learn_field(learn, &LearnTarget::library),
       learn_field(learn, &LearnTarget::skill), learn_field(learn, &LearnTarget::params)});
  if (r.empty()) return std::nullopt;
  return CreatedDemo{load_demo(*c, r.integer(0, 0)), load_job(*c, r.integer(0, 1))};
}

std::vector<DemoRow> SqlStore::demos(std::int64_t limit, std::int64_t after_id) {
  auto c = connection();
  auto r = c->query(std::string("SELECT ") + rows::kDemo.columns + " FROM demos WHERE id > $1 ORDER BY id LIMIT $2",
                    {after_id, rows::limit_of(limit)});
  return rows::read_rows(r, rows::kDemo);
}

void SqlStore::delete_demo(std::int64_t id) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  if (c->query(std::string("SELECT 1 FROM demos WHERE id = $1") + d_.lock_rows, {id}).empty())
    throw NotFound("demo " + std::to_string(id) + " does not exist");
  auto uses = c->query("SELECT library, skill, number FROM versions WHERE demo_id = $1 UNION "
                       "SELECT library, skill, version FROM version_demos WHERE demo_id = $1 ORDER BY 1, 2, 3 LIMIT 1", {id});
  if (!uses.empty())
    throw Conflict("demo " + std::to_string(id) + " is the lineage of skill version " + uses.text(0, 0) + "/" +
                   uses.text(0, 1) + " v" + std::to_string(uses.integer(0, 2)) +
                   "; delete the library (or that skill) first");
  c->query("DELETE FROM demos WHERE id = $1", {id});
  tx.commit();
}

bool SqlStore::recording_in_use(const std::string& sha256) {
  auto c = connection();
  return !c->query("SELECT 1 FROM demos WHERE recording_sha256 = $1 LIMIT 1", {sha256}).empty();
}

std::optional<JobRow> SqlStore::claim_job(const Claimant& by) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  auto r = c->query(std::string("UPDATE jobs SET state = 'running', attempts = attempts + 1, lease_owner = $1, lease_until = ") +
                        d_.now_plus_seconds(2) + ", updated_at = " + d_.now +
                        " WHERE id = (SELECT id FROM jobs WHERE state = 'queued' OR (state = 'running' AND lease_until < " +
                        d_.now + ") ORDER BY id LIMIT 1" + d_.skip_locked + ") RETURNING " + rows::kJob.columns,
                    {by.id, by.lease_seconds});
  if (r.empty()) return std::nullopt;
  JobRow job = rows::job(r, 0);
  if (job.kind == JobKind::extract)
    c->query(std::string("UPDATE demos SET status = 'running', updated_at = ") + d_.now + " WHERE id = $1", {job.demo_id});
  tx.commit();
  return job;
}

bool SqlStore::retry_job(const Claimant& by, std::int64_t job_id) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, d_, job_id, by);
  auto r = c->query(std::string("UPDATE jobs SET worker_kills = worker_kills + 1, lease_owner = NULL, lease_until = NULL, "
                                "state = CASE WHEN worker_kills + 1 >= $1 THEN 'failed' ELSE 'queued' END, "
                                "error = CASE WHEN worker_kills + 1 >= $1 THEN ") + rows::kGivenUpError +
                        " ELSE error END, updated_at = " + d_.now + " WHERE id = $2 RETURNING state, error",
                    {by.max_attempts, job_id});
  const bool again = r.text(0, 0) == "queued";
  if (job.kind == JobKind::extract)
    c->query(std::string("UPDATE demos SET status = $1, error = $2, updated_at = ") + d_.now + " WHERE id = $3",
             {again ? "queued" : "failed", again ? std::nullopt : r.optional_text(0, 1), job.demo_id});
  tx.commit();
  return again;
}

int SqlStore::renew_leases(const Claimant& by) {
  auto c = connection();
  return static_cast<int>(c->query(std::string("UPDATE jobs SET lease_until = ") + d_.now_plus_seconds(1) +
                                       " WHERE state = 'running' AND lease_owner = $2",
                                   {by.lease_seconds, by.id})
                              .affected());
}

JobRow SqlStore::job(std::int64_t id) {
  auto c = connection();
  return load_job(*c, id);
}

std::vector<JobRow> SqlStore::jobs(const JobFilter& filter, std::int64_t limit, std::int64_t after_id) {
  auto c = connection();
  // Every filter a bound parameter; NULL matches all.
  auto r = c->query(std::string("SELECT ") + rows::kJob.columns +
                        " FROM jobs WHERE id > $1 AND (CAST($2 AS TEXT) IS NULL OR state = $2)"
                        " AND (CAST($3 AS TEXT) IS NULL OR kind = $3) AND (CAST($4 AS BIGINT) IS NULL OR demo_id = $4)"
                        " ORDER BY id LIMIT $5",
                    {after_id, filter.state ? SqlArg(to_string(*filter.state)) : SqlArg(std::nullopt),
                     filter.kind ? SqlArg(to_string(*filter.kind)) : SqlArg(std::nullopt), filter.demo_id,
                     rows::limit_of(limit)});
  return rows::read_rows(r, rows::kJob);
}

JobRow SqlStore::enqueue_learn(std::int64_t demo_id, const LearnTarget& target) {
  auto c = connection();
  return insert_learn_job(*c, demo_id, target);
}

void SqlStore::set_progress(std::int64_t demo_id, std::int64_t done, std::int64_t total) {
  auto c = connection();
  c->query(std::string("UPDATE demos SET frames_done = $1, frames_total = $2, updated_at = ") + d_.now + " WHERE id = $3",
           {done, total, demo_id});
}

std::optional<JobRow> SqlStore::finish_extraction(const Claimant& by, std::int64_t job_id, const std::string& kind,
                                                  const std::string& content, const std::string& report) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, d_, job_id, by);
  c->query(std::string("UPDATE demos SET status = 'done', content_kind = $1, content = $2, report = $3, error = NULL, "
                       "updated_at = ") + d_.now + " WHERE id = $4",
           {kind, content, report, job.demo_id});
  c->query(std::string("UPDATE jobs SET state = 'done', error = NULL, lease_until = NULL, updated_at = ") + d_.now +
               " WHERE id = $1",
           {job_id});
  std::optional<JobRow> learn;
  if (job.library && job.skill) {
    learn = insert_learn_job(*c, job.demo_id, {*job.library, *job.skill, job.params.value_or("{}")});
    c->query("UPDATE jobs SET next_job = $1 WHERE id = $2", {learn->id, job_id});
  }
  tx.commit();
  return learn;
}

void SqlStore::fail_job(const Claimant& by, std::int64_t job_id, const std::string& error_json) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, d_, job_id, by);
  c->query(std::string("UPDATE jobs SET state = 'failed', error = $1, lease_until = NULL, updated_at = ") + d_.now +
               " WHERE id = $2",
           {error_json, job_id});
  if (job.kind == JobKind::extract)
    c->query(std::string("UPDATE demos SET status = 'failed', error = $1, updated_at = ") + d_.now + " WHERE id = $2",
             {error_json, job.demo_id});
  tx.commit();
}

JobRow SqlStore::cancel_job(std::int64_t job_id, const std::string& error_json) {
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  const JobRow job = load_job(*c, job_id);  // NotFound
  // Only while queued: the same row claim_job updates, in one statement, so one of them wins.
  auto r = c->query(std::string("UPDATE jobs SET state = 'failed', error = $1, updated_at = ") + d_.now +
                        " WHERE id = $2 AND state = 'queued' RETURNING " + rows::kJob.columns,
                    {error_json, job_id});
  if (r.empty())
    throw Conflict("job " + std::to_string(job_id) + " is " + to_string(job.state) +
                   (job.state == Status::running ? ": a running job finishes (it cannot be stopped halfway)" : ": it has ended"));
  if (job.kind == JobKind::extract)
    c->query(std::string("UPDATE demos SET status = 'failed', error = $1, updated_at = ") + d_.now + " WHERE id = $2",
             {error_json, job.demo_id});
  tx.commit();
  return rows::job(r, 0);
}

VersionRow SqlStore::finish_learning(const Claimant& by, std::int64_t job_id, const NewVersion& v) {
  const auto forget = changing_resolutions();  // a new latest version
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  const JobRow job = load_job(*c, job_id);  // NotFound
  require_lease(*c, d_, job_id, by);
  if (!job.library || !job.skill) throw Conflict("job " + std::to_string(job_id) + " is not a learn job");
  const std::string& lib = *job.library;
  const std::string& skill = *job.skill;
  const rows::NumberedVersion n = rows::number_version(*c, d_, lib, skill, v);
  if (n.inserted && v.distribution) rows::insert_distribution(*c, lib, skill, n.number, *v.distribution, v.demo_ids);
  const std::int64_t number = n.number;
  c->query(std::string("UPDATE jobs SET state = 'done', result_version = $1, error = NULL, lease_until = NULL, updated_at = ") +
               d_.now + " WHERE id = $2",
           {number, job_id});
  VersionRow out = rows::version_numbered(*c, lib, skill, number);
  tx.commit();
  return out;
}

int SqlStore::requeue_interrupted() {
  // Where servers share the database, only the jobs no live instance holds: the others keep theirs.
  std::string interrupted = "state = 'running'";
  if (d_.shared) interrupted += std::string(" AND (lease_until IS NULL OR lease_until < ") + d_.now + ")";
  auto c = connection();
  SqlTransaction tx(*c, d_.begin_write);
  auto r = c->query("UPDATE jobs SET state = 'queued', lease_owner = NULL, lease_until = NULL WHERE " + interrupted +
                    " RETURNING kind, demo_id");
  for (int i = 0; i < r.size(); ++i)
    if (r.text(i, 0) == "extract") c->query("UPDATE demos SET status = 'queued' WHERE id = $1", {r.integer(i, 1)});
  tx.commit();
  return r.size();
}

std::map<std::string, std::int64_t> SqlStore::job_counts() {
  auto c = connection();
  std::map<std::string, std::int64_t> out = {{"queued", 0}, {"running", 0}, {"done", 0}, {"failed", 0}};
  auto r = c->query("SELECT state, COUNT(*) FROM jobs GROUP BY state");
  for (int i = 0; i < r.size(); ++i) out[r.text(i, 0)] = r.integer(i, 1);
  return out;
}

std::int64_t SqlStore::database_bytes() {
  auto c = connection();
  return c->query(d_.database_bytes).integer(0, 0);
}

}  // namespace mimic::storage
