#pragma once
// Jobs in worker processes: mimicd runs each job (server/jobs/job_work.hpp) in a child process of its
// own, `mimicd --job-worker`, under resource limits (address space, CPU time, file size, open
// files, no core dumps), so that a recording that crashes its reader, or asks for more memory or
// CPU than a job may have, fails that job and nothing else (docs/reliability.md#hostile-input).
// The protocol, on a socket and a pipe: mimicd writes the job as one JSON line on the worker's stdin
// (followed by the demo's content, raw, for a learn job); the worker answers on file descriptor
// 3 with JSON lines, {"progress": [done, total]} as it goes, then {"ok": {kind, report},
// "payload_bytes": n} followed by n raw bytes (the content or skill document), or {"error":
// {code, message, field}}. Its stdout goes to stderr, so a library's chatter cannot corrupt
// the answer; its stderr is mimicd's log. A worker that dies with mimicd's job thread (it is
// killed too: PR_SET_PDEATHSIG) leaves nothing but its job's scratch folder, which mimicd removes.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "server/jobs/job_work.hpp"

namespace mimic::server {

struct WorkerLimits {
  std::uint64_t address_space = 1ull << 30;  // RLIMIT_AS: a job's memory (mimicd --worker-memory)
  std::uint64_t cpu_seconds = 3600;          // RLIMIT_CPU (mimicd --worker-cpu)
  // RLIMIT_FSIZE: past the 256 MiB an archive entry may have (learn/recording/archive_extract.hpp).
  std::uint64_t file_size = 320ull << 20;
  std::uint64_t open_files = 256;            // RLIMIT_NOFILE
};

struct JobSettings {
  // The worker: mimicd itself (/proc/self/exe) with `arguments`; empty runs every job in this
  // process instead (the tests below the socket and the API fuzzer, which have no worker binary).
  std::string executable;
  std::vector<std::string> arguments = {"--job-worker"};
  WorkerLimits limits;
  std::string models_dir;
  std::uint64_t keep_free_bytes = 0;          // --min-free-space, held while archives unpack
  std::uint64_t max_payload = 256ull << 20;   // the content a worker may hand back
};

class JobExecutor {
 public:
  explicit JobExecutor(JobSettings settings);
  // The job's outcome, also when its worker died (an error naming how), was killed from outside
  // (`interrupted`) or ran past twice its CPU limit in wall time (killed). Never throws.
  JobOutcome run(const JobInput& input, const JobProgress& progress);
  const JobSettings& settings() const { return settings_; }
  // The largest peak resident memory (bytes) any worker of this executor reached.
  std::uint64_t peak_worker_rss() const { return peak_rss_.load(); }

 private:
  JobOutcome run_in_worker(const JobInput& input, const JobProgress& progress);
  JobSettings settings_;
  HandModelsProvider models_;  // for jobs run in this process
  std::atomic<std::uint64_t> peak_rss_{0};
};

// mimicd --job-worker: one job from stdin, its progress and outcome on file descriptor 3.
// Returns the exit code.
int serve_job_worker();

}  // namespace mimic::server
