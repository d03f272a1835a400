#pragma once
// mimicd's settings: flags, each with an environment variable of the same meaning (flags win).
#include <cstdint>
#include <string>
#include <vector>

namespace mimic::server {

struct ServerConfig {
  std::string address = "127.0.0.1";     // MIMIC_ADDRESS
  std::uint16_t port = 8080;             // MIMIC_PORT; 0 picks a free port (printed at start)
  std::string data_dir = "data";         // MIMIC_DATA_DIR
  std::string recordings_dir;            // MIMIC_RECORDINGS_DIR; empty: data_dir/recordings
  // MIMIC_DATABASE: a postgresql:// URL; empty: SQLite in the data folder (storage/open_store.hpp).
  std::string database;
  std::string models_dir = MIMIC_MODELS_DIR_DEFAULT;  // MIMIC_MODELS_DIR (MediaPipe Hands models)
  int threads = 2;                       // MIMIC_THREADS: HTTP threads
  int job_workers = 1;                   // MIMIC_JOB_WORKERS
  double job_lease = 30;                 // MIMIC_JOB_LEASE: seconds a claimed job is this instance's without renewal
  std::uint64_t upload_limit = 2ull << 30;  // MIMIC_UPLOAD_LIMIT, bytes
  std::uint64_t body_limit = 64ull << 20;   // JSON request bodies (imports can be large)
  std::string token;                     // MIMIC_TOKEN: when set, writes need "Authorization: Bearer <token>"
  bool token_for_reads = false;          // MIMIC_TOKEN_FOR_READS: reads need it too
  std::size_t max_trajectory_samples = 100000;  // MIMIC_MAX_SAMPLES: per trajectory
  std::size_t max_batch = 100;           // start/goal pairs per POST .../trajectories
  std::size_t max_batch_samples = 1000000;  // MIMIC_MAX_BATCH_SAMPLES: samples in all of one batch's trajectories
  // Limits that keep one client from starving the others (docs/reliability.md).
  int request_timeout_s = 30;            // MIMIC_REQUEST_TIMEOUT: a request's header (and each body chunk) must arrive within this
  std::uint64_t min_upload_rate = 16 << 10;  // MIMIC_MIN_UPLOAD_RATE, bytes/s: slower uploads are cut off after the timeout
  int max_connections = 512;             // MIMIC_MAX_CONNECTIONS: more are answered 503 and closed
  int max_connections_per_client = 0;    // MIMIC_MAX_CONNECTIONS_PER_CLIENT: one address's share; 0: a quarter of the cap
  int max_uploads = 4;                   // MIMIC_MAX_UPLOADS: uploads streaming at once; more get 429
  std::size_t max_queued_jobs = 64;      // MIMIC_MAX_QUEUED_JOBS: uploads and learn requests get 429 beyond this
  std::uint64_t min_free_space = 64ull << 20;  // MIMIC_MIN_FREE_SPACE, bytes: an upload must leave this much free (else 507)
  // Hostile input (docs/reliability.md#hostile-input): jobs run in worker processes under limits.
  std::uint64_t worker_memory = 1ull << 30;  // MIMIC_WORKER_MEMORY, bytes: a job's address space
  int worker_cpu_seconds = 3600;         // MIMIC_WORKER_CPU: a job's CPU time
  int max_job_attempts = 3;              // MIMIC_MAX_JOB_ATTEMPTS: times a job's worker may be killed before the job fails
  // Writes (POST, PUT, PATCH, DELETE) name this server in Host, and come from its own pages when
  // they carry an Origin: more names and origins may be allowed ("*": any).
  std::vector<std::string> allowed_hosts;    // MIMIC_ALLOWED_HOSTS
  std::vector<std::string> allowed_origins;  // MIMIC_ALLOWED_ORIGINS
  std::string port_file;                 // write the bound port here once listening (tests)
  int grpc_port = -1;                    // MIMIC_GRPC_PORT: the gRPC face's port (0: a free one); -1: off
  std::string grpc_port_file;            // where the bound gRPC port is written once listening
};

}  // namespace mimic::server
