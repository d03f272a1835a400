#include "server/jobs/job_runner.hpp"

#include <chrono>
#include <cstdio>
#include <random>
#include <unistd.h>

#include "server/jobs/jobs.hpp"

namespace mimic::server {

namespace {

std::string instance_id() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  std::random_device random;
  char id[320];
  std::snprintf(id, sizeof id, "%s:%d:%08x", host, static_cast<int>(::getpid()), random());
  return id;
}

}  // namespace

JobRunner::JobRunner(storage::SkillStore& store, DataDir& data, int workers, JobSettings settings, double lease_seconds,
                     std::int64_t max_attempts)
    : store_(store), data_(data), claimant_{instance_id(), lease_seconds, max_attempts}, executor_(std::move(settings)) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  heartbeat_ = std::thread([this] { renew_leases(); });
}

// While jobs run, their leases are renewed every third of a lease: a missed renewal or two (a
// slow database) does not hand a job to another instance.
void JobRunner::renew_leases() {
  const auto period = std::chrono::duration<double>(claimant_.lease_seconds / 3);
  std::unique_lock lock(mutex_);
  while (!heartbeat_wake_.wait_for(lock, period, [&] { return stopping_.load(); })) {
    if (active_ == 0) continue;
    lock.unlock();
    try {
      store_.renew_leases(claimant_);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mimicd: cannot renew job leases: %s\n", e.what());
    }
    lock.lock();
  }
}

JobRunner::~JobRunner() { stop(); }

void JobRunner::notify() {
  {
    std::lock_guard lock(mutex_);
    ++pending_wakeups_;
  }
  wake_.notify_one();
}

void JobRunner::stop() {
  {
    std::lock_guard lock(mutex_);  // no wake-up is lost between a waiter's check and its wait
    stopping_ = true;
  }
  wake_.notify_all();
  heartbeat_wake_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
  if (heartbeat_.joinable()) heartbeat_.join();
}

// The outcome as the job recorded it; a job whose row is gone (its demo deleted meanwhile) or
// unreadable is not counted.
void JobRunner::count_finished(const storage::JobRow& job, bool extract, std::chrono::steady_clock::duration took) {
  try {
    const std::string outcome = storage::to_string(store_.job(job.id).state);
    metrics_.observe(extract ? "extract" : "learn", outcome, std::chrono::duration<double>(took).count());
  } catch (const std::exception&) {
  }
}

void JobRunner::work() {
  while (!stopping_) {
    std::optional<storage::JobRow> job;
    try {
      job = store_.claim_job(claimant_);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mimicd: cannot claim a job: %s\n", e.what());
    }
    if (!job) {
      // Sleep until notified; the timeout also picks up jobs queued by another path.
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(500), [&] { return stopping_ || pending_wakeups_ > 0; });
      if (pending_wakeups_ > 0) --pending_wakeups_;
      continue;
    }
    ++active_;
    const auto started = std::chrono::steady_clock::now();
    const bool extract = job->kind == storage::JobKind::extract;
    try {
      if (extract) {
        run_extract(claimant_, *job, store_, data_, executor_);
        notify();  // extraction may have queued a learn job
      } else {
        run_learn(claimant_, *job, store_, executor_);
      }
    } catch (const storage::Conflict& e) {
      // Its lease ran out (this instance stalled) and another instance holds the job now.
      std::fprintf(stderr, "mimicd: job %lld left to its new holder: %s\n", static_cast<long long>(job->id), e.what());
    } catch (const std::exception& e) {
      // The job could not even record its failure (the database refused): it stays running, and
      // is claimed again once its lease runs out (or requeued at the next start). The worker carries on.
      std::fprintf(stderr, "mimicd: job %lld: %s\n", static_cast<long long>(job->id), e.what());
    }
    count_finished(*job, extract, std::chrono::steady_clock::now() - started);
    --active_;
  }
}

}  // namespace mimic::server
