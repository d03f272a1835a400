#include "server/job_runner.hpp"

#include <chrono>
#include <cstdio>

#include "server/jobs.hpp"

namespace mimic::server {

JobRunner::JobRunner(storage::SkillStore& store, DataDir& data, int workers, std::string models_dir)
    : store_(store), data_(data), hand_models_(std::move(models_dir)) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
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
  stopping_ = true;
  wake_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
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
      job = store_.claim_job();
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
        run_extract(*job, store_, data_, hand_models_);
        notify();  // extraction may have queued a learn job
      } else {
        run_learn(*job, store_);
      }
    } catch (const std::exception& e) {
      // The job could not even record its failure (the database refused): it stays running and
      // is requeued at the next start. The worker carries on.
      std::fprintf(stderr, "mimicd: job %lld: %s\n", static_cast<long long>(job->id), e.what());
    }
    count_finished(*job, extract, std::chrono::steady_clock::now() - started);
    --active_;
  }
}

}  // namespace mimic::server
