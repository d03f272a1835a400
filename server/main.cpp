// mimicd: the Mimic server. Flags override environment variables; see --help.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <boost/asio/signal_set.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/build_info.hpp"
#include "server/app.hpp"
#include "server/http_server.hpp"
#include "storage/sqlite_store.hpp"

using namespace mimic::server;

namespace {

template <class T>
void from_env(const char* name, T& value) {
  const char* v = std::getenv(name);
  if (!v || !*v) return;
  if constexpr (std::is_same_v<T, std::string>) {
    value = v;
  } else if constexpr (std::is_same_v<T, bool>) {
    value = std::string(v) == "1" || std::string(v) == "true";
  } else {
    try {
      value = static_cast<T>(std::stoull(v));
    } catch (const std::exception&) {
      throw std::runtime_error(std::string(name) + " must be a number, got '" + v + "'");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  ServerConfig config;
  CLI::App cli{"mimicd: the Mimic skill server"};
  cli.set_version_flag("--version", "mimicd " + mimic::build_info().version);
  try {
    from_env("MIMIC_ADDRESS", config.address);
    from_env("MIMIC_PORT", config.port);
    from_env("MIMIC_DATA_DIR", config.data_dir);
    from_env("MIMIC_MODELS_DIR", config.models_dir);
    from_env("MIMIC_THREADS", config.threads);
    from_env("MIMIC_JOB_WORKERS", config.job_workers);
    from_env("MIMIC_UPLOAD_LIMIT", config.upload_limit);
    from_env("MIMIC_TOKEN", config.token);
    from_env("MIMIC_TOKEN_FOR_READS", config.token_for_reads);
    from_env("MIMIC_MAX_SAMPLES", config.max_trajectory_samples);
    from_env("MIMIC_REQUEST_TIMEOUT", config.request_timeout_s);
    from_env("MIMIC_MIN_UPLOAD_RATE", config.min_upload_rate);
    from_env("MIMIC_MAX_CONNECTIONS", config.max_connections);
    from_env("MIMIC_MAX_UPLOADS", config.max_uploads);
    from_env("MIMIC_MAX_QUEUED_JOBS", config.max_queued_jobs);
    from_env("MIMIC_MIN_FREE_SPACE", config.min_free_space);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimicd: %s\n", e.what());
    return 2;
  }
  cli.add_option("--address", config.address, "Address to listen on (MIMIC_ADDRESS)")->capture_default_str();
  cli.add_option("--port", config.port, "Port; 0 picks a free one (MIMIC_PORT)")->capture_default_str();
  cli.add_option("--data-dir", config.data_dir, "Data folder: database and recordings (MIMIC_DATA_DIR)")->capture_default_str();
  cli.add_option("--models-dir", config.models_dir, "Hand-landmark models (MIMIC_MODELS_DIR)")->capture_default_str();
  cli.add_option("--threads", config.threads, "HTTP threads (MIMIC_THREADS)")->check(CLI::Range(1, 256))->capture_default_str();
  cli.add_option("--job-workers", config.job_workers, "Job workers (MIMIC_JOB_WORKERS)")->check(CLI::Range(1, 64))->capture_default_str();
  cli.add_option("--upload-limit", config.upload_limit, "Largest upload in bytes (MIMIC_UPLOAD_LIMIT)")->capture_default_str();
  cli.add_option("--token", config.token, "Bearer token required for writes (MIMIC_TOKEN)");
  cli.add_flag("--token-for-reads", config.token_for_reads, "Reads need the token too (MIMIC_TOKEN_FOR_READS)");
  cli.add_option("--max-samples", config.max_trajectory_samples, "Most samples in one trajectory (MIMIC_MAX_SAMPLES)")->capture_default_str();
  cli.add_option("--request-timeout", config.request_timeout_s, "Seconds a request header (and each body chunk) may take (MIMIC_REQUEST_TIMEOUT)")->check(CLI::Range(1, 3600))->capture_default_str();
  cli.add_option("--min-upload-rate", config.min_upload_rate, "Bytes/s an upload must average after the first timeout period (MIMIC_MIN_UPLOAD_RATE)")->capture_default_str();
  cli.add_option("--max-connections", config.max_connections, "Open connections; more are answered 503 (MIMIC_MAX_CONNECTIONS)")->check(CLI::Range(1, 1 << 20))->capture_default_str();
  cli.add_option("--max-uploads", config.max_uploads, "Uploads streaming at once; more are answered 429 (MIMIC_MAX_UPLOADS)")->check(CLI::Range(1, 1024))->capture_default_str();
  cli.add_option("--max-queued-jobs", config.max_queued_jobs, "Waiting jobs; more uploads or learn requests are answered 429 (MIMIC_MAX_QUEUED_JOBS)")->check(CLI::Range(1, 1 << 20))->capture_default_str();
  cli.add_option("--min-free-space", config.min_free_space, "Bytes an upload must leave free in the data folder, else 507 (MIMIC_MIN_FREE_SPACE)")->capture_default_str();
  cli.add_option("--port-file", config.port_file, "Write the bound port to this file once listening");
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
  try {
    DataDir data(config.data_dir);
    mimic::storage::SqliteStore store(data.database_path(), config.threads + config.job_workers + 2);
    const int requeued = store.requeue_interrupted();
    // Video recordings need the MediaPipe Hands models; say so at start rather than at the first upload.
    if (!std::filesystem::exists(config.models_dir + "/palm_detection_full.tflite"))
      std::fprintf(stderr, "mimicd: no MediaPipe Hands models in %s: RGB-D recordings cannot be extracted "
                   "(run scripts/fetch_models, or pass --models-dir)\n", config.models_dir.c_str());
    JobRunner jobs(store, data, config.job_workers, config.models_dir);
    App app(config, data, store, jobs);
    HttpServer server(app);
    const std::uint16_t port = server.listen(config.address, config.port);
    // Said before the port file appears: whoever waits for the file finds this line written.
    std::fprintf(stderr, "mimicd: listening on http://%s:%u, data in %s (%d interrupted job(s) requeued, %zu partial upload(s) removed)\n",
                 config.address.c_str(), port, config.data_dir.c_str(), requeued, data.partial_uploads_removed());
    if (!config.port_file.empty()) {
      const std::string tmp = config.port_file + ".tmp";
      std::ofstream(tmp) << port << "\n";
      std::rename(tmp.c_str(), config.port_file.c_str());
    }
    boost::asio::signal_set signals(server.io(), SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int sig) {
      if (ec) return;
      std::fprintf(stderr, "mimicd: signal %d: finishing running jobs, then stopping\n", sig);
      app.set_draining(true);
      jobs.stop();  // running jobs finish; queued ones stay queued for the next start
      server.stop();
    });
    server.run(config.threads);
    jobs.stop();
    std::fprintf(stderr, "mimicd: stopped\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimicd: %s\n", e.what());
    return 1;
  }
  return 0;
}
