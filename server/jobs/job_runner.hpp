#pragma once
// A pool of job workers. Jobs live in the store (SQLite): a worker claims the oldest queued job,
// runs it (in a worker process of its own, server/jobs/job_worker.hpp) and records the result, so a
// crash loses nothing: at start-up interrupted jobs are put back in the queue and run again. HTTP threads never run jobs, so trajectory requests are not blocked by them.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "server/data/data_dir.hpp"
#include "server/jobs/job_worker.hpp"
#include "server/jobs/jobs.hpp"
#include "server/metrics/metrics.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

class JobRunner {
 public:
  // Jobs are claimed under a lease of `lease_seconds` (renewed every third of it while they run),
  // in the name of this process: its host, pid and a random number; a job whose worker is killed
  // `max_attempts` times is failed. `settings` says how jobs run (their worker process).
  JobRunner(storage::SkillStore& store, DataDir& data, int workers, JobSettings settings, double lease_seconds = 30,
            std::int64_t max_attempts = 3);
  ~JobRunner();  // stop()
  // Wakes a worker (a job was queued).
  void notify();
  // Lets running jobs finish, then joins the workers; queued jobs stay queued for next start.
  void stop();
  int active() const { return active_.load(); }
  const storage::Claimant& claimant() const { return claimant_; }
  const JobMetrics& metrics() const { return metrics_; }
  std::uint64_t peak_worker_rss() const { return executor_.peak_worker_rss(); }
  // Runs work on a user's bytes outside the job queue the way jobs run (a recording's frame cache).
  JobExecutor& executor() { return executor_; }

 private:
  void work();
  void renew_leases();
  void count_finished(const storage::JobRow& job, bool extract, std::chrono::steady_clock::duration took);

  storage::SkillStore& store_;
  DataDir& data_;
  storage::Claimant claimant_;
  JobExecutor executor_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> active_{0};
  JobMetrics metrics_;
  std::uint64_t pending_wakeups_ = 0;
  std::vector<std::thread> threads_;
  std::thread heartbeat_;
  std::condition_variable heartbeat_wake_;  // its own: a worker's notify_one must reach a worker
};

}  // namespace mimic::server
