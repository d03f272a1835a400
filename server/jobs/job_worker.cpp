#include "server/jobs/job_worker.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <system_error>


extern char** environ;

namespace mimic::server {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kAnswerFd = 3;

// GCC says so with __SANITIZE_ADDRESS__, clang with __has_feature.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// To the worker's stdin, a socket: a worker gone before it read its job is EPIPE, never SIGPIPE.
bool send_all(int fd, const std::string& s) {
  const char* p = s.data();
  std::size_t n = s.size();
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// Lines and raw bytes from the worker's answer pipe, every read within the job's deadline.
class PipeReader {
 public:
  enum class Got { ok, eof, timeout, too_long };
  PipeReader(int fd, Clock::time_point deadline) : fd_(fd), deadline_(deadline) {}

  Got line(std::string& out, std::size_t max) {
    for (;;) {
      const auto nl = buffer_.find('\n', at_);
      if (nl != std::string::npos) {
        out.assign(buffer_, at_, nl - at_);
        at_ = nl + 1;
        return Got::ok;
      }
      if (buffer_.size() - at_ > max) return Got::too_long;
      if (const Got g = fill(); g != Got::ok) return g;
    }
  }

  Got bytes(std::string& out, std::size_t n) {
    out.clear();
    out.reserve(n);
    const std::size_t buffered = std::min(n, buffer_.size() - at_);
    out.append(buffer_, at_, buffered);
    at_ += buffered;
    while (out.size() < n) {
      if (const Got g = wait(); g != Got::ok) return g;
      const std::size_t before = out.size();
      out.resize(n);
      const ssize_t got = ::read(fd_, out.data() + before, n - before);
      if (got < 0 && errno == EINTR) {
        out.resize(before);
        continue;
      }
      if (got <= 0) return Got::eof;
      out.resize(before + static_cast<std::size_t>(got));
    }
    return Got::ok;
  }

 private:
  Got wait() {
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
      if (left <= 0) return Got::timeout;
      pollfd p{fd_, POLLIN, 0};
      const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, INT_MAX)));
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) return Got::timeout;
      return Got::ok;  // readable, closed or failed: read() tells which
    }
  }

  Got fill() {
    if (const Got g = wait(); g != Got::ok) return g;
    if (at_ > (1u << 20)) buffer_.erase(0, std::exchange(at_, 0));
    char chunk[1 << 16];
    ssize_t got;
    do got = ::read(fd_, chunk, sizeof chunk);
    while (got < 0 && errno == EINTR);
    if (got <= 0) return Got::eof;
    buffer_.append(chunk, static_cast<std::size_t>(got));
    return Got::ok;
  }

  int fd_;
  Clock::time_point deadline_;
  std::string buffer_;
  std::size_t at_ = 0;
};

struct Child {
  pid_t pid = -1;
  int to = -1;    // the worker's stdin
  int from = -1;  // its answers (its descriptor 3)
};

// fork + exec under the limits. Everything the child needs is made before fork: between the two
// it only calls what is async-signal-safe (mimicd has other threads).
Child spawn(const JobSettings& s) {
  std::vector<std::string> args = {"mimicd"};
  args.insert(args.end(), s.arguments.begin(), s.arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Fewer malloc arenas: each reserves 64 MiB of address space, which RLIMIT_AS counts.
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "MALLOC_ARENA_MAX=", 17) != 0) env.emplace_back(*e);
  env.emplace_back("MALLOC_ARENA_MAX=2");
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  struct Limit {
    int resource;
    rlimit value;
  };
  std::vector<Limit> limits = {
      {RLIMIT_CPU, {s.limits.cpu_seconds, s.limits.cpu_seconds + 5}},  // SIGXCPU, then SIGKILL
      {RLIMIT_FSIZE, {s.limits.file_size, s.limits.file_size}},
      {RLIMIT_NOFILE, {s.limits.open_files, s.limits.open_files}},
      {RLIMIT_CORE, {0, 0}},  // a crash must not leave a core dump of a job's size on the disk
  };
  // AddressSanitizer reserves terabytes of shadow address space: the sanitized build's workers run
  // without this one limit (docs/reliability.md#hostile-input).
  if (!kAddressSanitizer) limits.push_back({RLIMIT_AS, {s.limits.address_space, s.limits.address_space}});
  // Never above what mimicd itself was given (a quota, ulimit): a worker cannot raise a hard limit.
  for (Limit& l : limits) {
    rlimit own{};
    if (::getrlimit(l.resource, &own) != 0 || own.rlim_max == RLIM_INFINITY) continue;
    l.value.rlim_max = std::min(l.value.rlim_max, own.rlim_max);
    l.value.rlim_cur = std::min(l.value.rlim_cur, l.value.rlim_max);
  }
  const std::string executable = s.executable;

  int to_child[2], from_child[2];  // [0]: the child's end of to_child, the parent's of from_child
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, to_child) != 0) throw std::system_error(errno, std::generic_category(), "socketpair");
  if (::pipe2(from_child, O_CLOEXEC) != 0) {
    const int err = errno;
    ::close(to_child[0]), ::close(to_child[1]);
    throw std::system_error(err, std::generic_category(), "pipe2");
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    for (int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) ::close(fd);
    throw std::system_error(err, std::generic_category(), "fork");
  }
  if (pid == 0) {
    if (::dup2(to_child[0], 0) < 0) ::_exit(126);
    if (from_child[1] == kAnswerFd) ::fcntl(kAnswerFd, F_SETFD, 0);  // dup2 onto itself keeps O_CLOEXEC
    else if (::dup2(from_child[1], kAnswerFd) < 0) ::_exit(126);
    if (::dup2(2, 1) < 0) ::_exit(126);  // stdout to the log
    // No descriptor of mimicd's (sockets, the database) survives into the worker.
    if (::syscall(SYS_close_range, kAnswerFd + 1, ~0U, 0) != 0)
      for (int fd = kAnswerFd + 1; fd < 65536; ++fd) ::close(fd);
    for (const Limit& l : limits)
      if (::setrlimit(l.resource, &l.value) != 0) {
        static const char kWhy[] = "mimicd: a job worker could not take its resource limits\n";
        (void)!::write(2, kWhy, sizeof kWhy - 1);
        ::_exit(126);
      }
    sigset_t none;
    ::sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::setpgid(0, 0);  // a terminal's Ctrl-C stops mimicd, which lets its jobs finish: not the workers
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with the job thread that waits for it
    if (::getppid() != parent) ::_exit(125);
    ::execve(executable.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(to_child[0]);
  ::close(from_child[1]);
  ::shutdown(to_child[1], SHUT_RD);
  return {pid, to_child[1], from_child[0]};
}

std::string signal_name(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

}  // namespace

JobExecutor::JobExecutor(JobSettings settings) : settings_(std::move(settings)), models_(settings_.models_dir) {}

JobOutcome JobExecutor::run(const JobInput& input, const JobProgress& progress) {
  if (settings_.executable.empty()) return do_job(input, models_, progress);
  return run_in_worker(input, progress);
}

JobOutcome JobExecutor::run_in_worker(const JobInput& input, const JobProgress& progress) {
  const bool learning = input.kind == "learn" || input.kind == "learn_demos";
  const std::string input_code = learning ? "unlearnable" : "unusable_recording";
  const std::string failed_code = learning ? "learning_failed" : "extraction_failed";
  const std::string what = learning ? "learning from this demo" : "reading this recording";
  JobOutcome out;
  Child child;
  try {
    child = spawn(settings_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimicd: cannot start a job worker: %s\n", e.what());
    out.error = job_error(failed_code, "the job's worker process could not be started (the server's log has the details)");
    return out;
  }
  (void)(send_all(child.to, dump_json(input.header()) + "\n") && send_all(child.to, input.content));
  ::close(child.to);

  // A worker stuck without using its CPU (a deadlock, a blocked read) is stopped at twice its CPU limit.
  const auto wall = std::chrono::seconds(2 * settings_.limits.cpu_seconds + 60);
  PipeReader reader(child.from, Clock::now() + wall);
  bool answered = false, timed_out = false;
  std::string line;
  for (;;) {
    const PipeReader::Got got = reader.line(line, 1 << 20);
    if (got == PipeReader::Got::timeout) timed_out = true;
    if (got != PipeReader::Got::ok) break;
    const Json j = Json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) break;
    if (const auto p = j.find("progress"); p != j.end() && p->is_array() && p->size() == 2) {
      if (progress) progress(p->at(0).get<std::size_t>(), p->at(1).get<std::size_t>());
      continue;
    }
    if (const auto e = j.find("error"); e != j.end() && e->is_object()) {
      out.error = *e;
      answered = true;
      break;
    }
    const auto ok = j.find("ok");
    if (ok == j.end() || !ok->is_object()) break;
    const std::uint64_t n = j.value("payload_bytes", std::uint64_t{0});
    if (n > settings_.max_payload) {
      ::kill(child.pid, SIGKILL);
      out.error = job_error(input_code, "the job's result is " + std::to_string(n >> 20) + " MiB, more than a demo may store (" +
                                            std::to_string(settings_.max_payload >> 20) + " MiB)");
      answered = true;
      break;
    }
    const PipeReader::Got payload = reader.bytes(out.payload, n);
    if (payload == PipeReader::Got::timeout) timed_out = true;
    if (payload != PipeReader::Got::ok) break;
    out.ok = true;
    out.kind = ok->value("kind", "");
    out.report = ok->value("report", Json(nullptr));
    answered = true;
    break;
  }
  if (timed_out) ::kill(child.pid, SIGKILL);
  ::close(child.from);
  int status = 0;
  rusage usage{};
  while (::wait4(child.pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  const auto rss = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // ru_maxrss counts KiB
  for (auto seen = peak_rss_.load(); rss > seen && !peak_rss_.compare_exchange_weak(seen, rss);) {
  }
  if (answered) return out;
  out = JobOutcome{};
  if (timed_out) {
    out.error = job_error(input_code, what + " took longer than " + std::to_string(wall.count()) + " s and was stopped");
  } else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU) {
    out.error = job_error(input_code, what + " used more than the " + std::to_string(settings_.limits.cpu_seconds) +
                                          " s of CPU time a job may use (mimicd --worker-cpu); nothing was stored from it");
  } else if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGKILL || WTERMSIG(status) == SIGTERM ||
                                      WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGHUP)) {
    // Sent from outside (the OOM killer, a service manager stopping the lot, an operator): not
    // the job's doing, as far as anyone can tell.
    out.interrupted = true;
    out.error = job_error(failed_code, "the job's worker was killed from outside (" + signal_name(WTERMSIG(status)) + ")");
  } else if (WIFSIGNALED(status)) {
    out.error = job_error(input_code, what + " crashed its reader (" + signal_name(WTERMSIG(status)) +
                                          "): the file is malformed or hostile; nothing was stored from it");
  } else {
    out.error = job_error(failed_code, "the job's worker ended without a result (exit code " +
                                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  return out;
}

int serve_job_worker() {
  std::signal(SIGXFSZ, SIG_IGN);  // past RLIMIT_FSIZE a write fails (EFBIG), answered as an error
  std::signal(SIGPIPE, SIG_IGN);
  std::FILE* answer = ::fdopen(kAnswerFd, "w");
  if (!answer) {
    std::fprintf(stderr, "mimicd --job-worker: no answer pipe (descriptor 3); it is started by mimicd\n");
    return 2;
  }
  std::string header;
  if (!std::getline(std::cin, header)) return 2;
  JobInput input;
  try {
    const Json j = Json::parse(header);
    input = JobInput::from_header(j);
    input.content.resize(j.at("content_bytes").get<std::size_t>());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimicd --job-worker: unreadable job: %s\n", e.what());
    return 2;
  }
  if (!std::cin.read(input.content.data(), static_cast<std::streamsize>(input.content.size()))) return 2;
  const auto send = [&](const Json& j) {
    const std::string text = dump_json(j) + "\n";
    std::fwrite(text.data(), 1, text.size(), answer);
  };
  HandModelsProvider models(input.models_dir);
  const JobOutcome out = do_job(input, models, [&](std::size_t done, std::size_t total) {
    send({{"progress", {done, total}}});
    std::fflush(answer);
  });
  if (out.ok) {
    send({{"ok", {{"kind", out.kind}, {"report", out.report}}}, {"payload_bytes", out.payload.size()}});
    std::fwrite(out.payload.data(), 1, out.payload.size(), answer);
  } else {
    send({{"error", out.error}});
  }
  return std::fclose(answer) == 0 ? 0 : 4;
}

}  // namespace mimic::server
