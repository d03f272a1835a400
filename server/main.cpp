// mimicd: the Mimic server. Each flag may come from its MIMIC_* environment variable instead,
// through the same parsing and range checks; a flag given wins. See --help.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <boost/asio/signal_set.hpp>
#include <csignal>
#include <cstdint>
#include <stdlib.h>
#include <optional>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/build_info.hpp"
#include "server/app/app.hpp"
#include "server/grpc/grpc_face.hpp"
#include "server/jobs/job_worker.hpp"
#include "server/routes/routes.hpp"
#include "server/transport/http_server.hpp"
#include "storage/open_store.hpp"

using namespace mimic::server;

namespace {

// The bound port, for whoever waits for the file (tests): written whole, then renamed into place.
void write_port_file(const std::string& path, int port) {
  if (path.empty()) return;
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << port << "\n";
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  // A job's worker process (server/jobs/job_worker.hpp): mimicd starts itself so, for every job.
  if (argc == 2 && std::string(argv[1]) == "--job-worker") return serve_job_worker();
  ServerConfig config;
  CLI::App cli{"mimicd: the Mimic skill server"};
  cli.set_version_flag("--version", "mimicd " + mimic::build_info().version);
  cli.add_option("--address", config.address, "Address to listen on")->envname("MIMIC_ADDRESS")->capture_default_str();
  cli.add_option("--port", config.port, "Port; 0 picks a free one")->envname("MIMIC_PORT")->capture_default_str();
  cli.add_option("--data-dir", config.data_dir, "Data folder: database and recordings")->envname("MIMIC_DATA_DIR")->capture_default_str();
  cli.add_option("--recordings-dir", config.recordings_dir, "Where recordings are stored (by sha256); instances on one database share one; default: DATA_DIR/recordings")->envname("MIMIC_RECORDINGS_DIR");
  cli.add_option("--database", config.database, "A postgresql:// URL to share one database between instances; none: SQLite in the data folder")
      ->envname("MIMIC_DATABASE")
      ->check([](const std::string& v) { return v.empty() || mimic::storage::is_postgres_url(v) ? std::string() : std::string("must be a postgresql:// URL"); });
  cli.add_option("--models-dir", config.models_dir, "Hand-landmark models")->envname("MIMIC_MODELS_DIR")->capture_default_str();
  cli.add_option("--threads", config.threads, "HTTP threads")->envname("MIMIC_THREADS")->check(CLI::Range(1, 256))->capture_default_str();
  cli.add_option("--job-workers", config.job_workers, "Job workers")->envname("MIMIC_JOB_WORKERS")->check(CLI::Range(1, 64))->capture_default_str();
  cli.add_option("--job-lease", config.job_lease, "Seconds a running job stays this instance's without a renewal; another instance on the same database claims it after")->envname("MIMIC_JOB_LEASE")->check(CLI::Range(1.0, 3600.0))->capture_default_str();
  cli.add_option("--upload-limit", config.upload_limit, "Largest upload in bytes")->envname("MIMIC_UPLOAD_LIMIT")->capture_default_str();
  cli.add_option("--token", config.token, "Bearer token required for writes")->envname("MIMIC_TOKEN");
  cli.add_flag("--token-for-reads", config.token_for_reads, "Reads need the token too")->envname("MIMIC_TOKEN_FOR_READS");
  cli.add_option("--max-samples", config.max_trajectory_samples, "Most samples in one trajectory")->envname("MIMIC_MAX_SAMPLES")->capture_default_str();
  cli.add_option("--request-timeout", config.request_timeout_s, "Seconds a request header (and each body chunk) may take")->envname("MIMIC_REQUEST_TIMEOUT")->check(CLI::Range(1, 3600))->capture_default_str();
  cli.add_option("--min-upload-rate", config.min_upload_rate, "Bytes/s an upload must average after the first timeout period")->envname("MIMIC_MIN_UPLOAD_RATE")->capture_default_str();
  cli.add_option("--max-connections", config.max_connections, "Open connections; more are answered 503")->envname("MIMIC_MAX_CONNECTIONS")->check(CLI::Range(1, 1 << 20))->capture_default_str();
  cli.add_option("--max-uploads", config.max_uploads, "Uploads streaming at once; more are answered 429")->envname("MIMIC_MAX_UPLOADS")->check(CLI::Range(1, 1024))->capture_default_str();
  cli.add_option("--max-queued-jobs", config.max_queued_jobs, "Waiting jobs; more uploads or learn requests are answered 429")->envname("MIMIC_MAX_QUEUED_JOBS")->check(CLI::Range(1, 1 << 20))->capture_default_str();
  cli.add_option("--min-free-space", config.min_free_space, "Bytes an upload, or a job unpacking an archive, must leave free in the data folder, else 507 (or the job fails)")->envname("MIMIC_MIN_FREE_SPACE")->capture_default_str();
  cli.add_option("--max-connections-per-client", config.max_connections_per_client, "Open connections from one address; more are answered 503; 0: a quarter of --max-connections")->envname("MIMIC_MAX_CONNECTIONS_PER_CLIENT")->check(CLI::Range(0, 1 << 20))->capture_default_str();
  cli.add_option("--max-batch-samples", config.max_batch_samples, "Samples in all the trajectories of one POST .../trajectories")->envname("MIMIC_MAX_BATCH_SAMPLES")->check(CLI::Range(1, 1 << 30))->capture_default_str();
  cli.add_option("--worker-memory", config.worker_memory, "Bytes of address space a job's worker process may use")->envname("MIMIC_WORKER_MEMORY")->check(CLI::Range(std::uint64_t{64} << 20, std::uint64_t{1} << 46))->capture_default_str();
  cli.add_option("--worker-cpu", config.worker_cpu_seconds, "Seconds of CPU time a job's worker process may use")->envname("MIMIC_WORKER_CPU")->check(CLI::Range(1, 1 << 24))->capture_default_str();
  cli.add_option("--max-job-attempts", config.max_job_attempts, "Times a job's worker may be killed from outside (out of memory) before the job is failed instead of run again")->envname("MIMIC_MAX_JOB_ATTEMPTS")->check(CLI::Range(1, 1 << 20))->capture_default_str();
  cli.add_option("--allowed-hosts", config.allowed_hosts, "Host names writes may be sent to, besides IP addresses, localhost and this machine's name ('*': any); comma-separated")->envname("MIMIC_ALLOWED_HOSTS")->delimiter(',');
  cli.add_option("--allowed-origins", config.allowed_origins, "Web origins (scheme://host:port) whose pages may write, besides this server's own ('*': any); comma-separated")->envname("MIMIC_ALLOWED_ORIGINS")->delimiter(',');
  cli.add_option("--port-file", config.port_file, "Write the bound port to this file once listening");
  cli.add_option("--grpc-port", config.grpc_port, "The gRPC face (mimic.v1.SkillLibrary, health, reflection) on this port of --address; 0 picks a free one; off unless given")
      ->envname("MIMIC_GRPC_PORT")->check(CLI::Range(-1, 65535));
  cli.add_option("--grpc-port-file", config.grpc_port_file, "Write the bound gRPC port to this file once listening");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "mimicd: %s (see mimicd --help)\n", e.what());
    return 2;
  }

  // Past a file-size limit (RLIMIT_FSIZE) a write fails with EFBIG, answered 507, instead of
  // the signal ending the server.
  std::signal(SIGXFSZ, SIG_IGN);
  std::signal(SIGPIPE, SIG_IGN);  // a job worker that died: its pipe's write fails (EPIPE) instead
  try {
    DataDir data(config.data_dir, config.recordings_dir);
    // rosbag_storage's plugin loader writes a cache under $ROS_HOME (else ~/.ros): inside the data
    // folder, as everything mimicd writes. Set before any thread starts, inherited by the workers.
    ::setenv("ROS_HOME", std::filesystem::absolute(data.ros_home()).c_str(), 1);
    const auto opened = mimic::storage::open_store(config.database, data.database_path(), config.threads + config.job_workers + 2);
    mimic::storage::SkillStore& store = *opened;
    const int requeued = store.requeue_interrupted();
    // Video recordings need the MediaPipe Hands models; say so at start rather than at the first upload.
    if (!std::filesystem::exists(config.models_dir + "/palm_detection_full.tflite"))
      std::fprintf(stderr, "mimicd: no MediaPipe Hands models in %s: RGB-D recordings cannot be extracted "
                   "(run scripts/fetch_models, or pass --models-dir)\n", config.models_dir.c_str());
    JobSettings job_settings;
    job_settings.executable = "/proc/self/exe";  // this very binary, even once an upgrade replaced the file
    job_settings.models_dir = config.models_dir;
    job_settings.keep_free_bytes = config.min_free_space;
    job_settings.limits.address_space = config.worker_memory;
    job_settings.limits.cpu_seconds = static_cast<std::uint64_t>(config.worker_cpu_seconds);
    JobRunner jobs(store, data, config.job_workers, job_settings, config.job_lease, config.max_job_attempts);
    App app(config, data, store, jobs);
    add_routes(app);
    HttpServer server(app);
    const std::uint16_t port = server.listen(config.address, config.port);
    std::optional<GrpcFace> grpc_face;
    // SIGINT and SIGTERM are taken before any port file says where this server is: a stop sent as
    // soon as one appears (a supervisor, a test) drains and stops, instead of the signal's default
    // death (exit -15: once seen under the sanitizer's slower start).
    boost::asio::signal_set signals(server.io(), SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int sig) {
      if (ec) return;
      std::fprintf(stderr, "mimicd: signal %d: finishing running jobs, then stopping\n", sig);
      app.set_draining(true);
      if (grpc_face) grpc_face->stop();
      jobs.stop();  // running jobs finish; queued ones stay queued for the next start
      server.stop();
    });
    // The gRPC face, on its own port (its own threads: gRPC's), over the same App.
    if (config.grpc_port >= 0) {
      grpc_face.emplace(app);
      const int bound = grpc_face->start(config.address, config.grpc_port);
      std::fprintf(stderr, "mimicd: gRPC (mimic.v1.SkillLibrary) on %s:%d\n",
                   config.address.find(':') != std::string::npos ? ("[" + config.address + "]").c_str() : config.address.c_str(), bound);
      write_port_file(config.grpc_port_file, bound);
    }
    // Said before the port file appears: whoever waits for the file finds this line written.
    // An IPv6 address goes in brackets in a URL (http://[::1]:8080).
    const std::string host = config.address.find(':') != std::string::npos ? "[" + config.address + "]" : config.address;
    std::fprintf(stderr, "mimicd: listening on http://%s:%u, data in %s, %s database (%d interrupted job(s) requeued, %zu partial upload(s) removed)\n",
                 host.c_str(), port, config.data_dir.c_str(), mimic::storage::store_kind(config.database).c_str(), requeued,
                 data.partial_uploads_removed());
    write_port_file(config.port_file, port);
    server.run(config.threads);
    jobs.stop();
    std::fprintf(stderr, "mimicd: stopped\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimicd: %s\n", e.what());
    return 1;
  }
  return 0;
}
