// JobExecutor's side of the worker protocol (server/jobs/job_worker.hpp), with /bin/sh standing in for
// `mimicd --job-worker`: a worker that crashes, is killed, overruns its CPU time or answers is read
// as it should be, and the limits and the closed descriptors are those the worker really has.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <string>

#include "server/jobs/job_worker.hpp"

using namespace mimic::server;

namespace {

// A "worker" that runs `script` in sh; it answers on descriptor 3 as mimicd's worker does.
JobExecutor shell(const std::string& script, WorkerLimits limits = {}) {
  JobSettings s;
  s.executable = "/bin/sh";
  s.arguments = {"-c", script};
  s.limits = limits;
  return JobExecutor(s);
}

JobInput extraction() {
  JobInput in;
  in.kind = "extract";
  in.format = "bag";
  return in;
}

std::string message_of(const JobOutcome& out) { return out.error.value("message", ""); }

}  // namespace

TEST(JobWorker, AnAnswerWithProgressAndAPayloadIsRead) {
  JobExecutor executor = shell(
      R"sh(read job; printf '{"progress":[1,2]}\n{"progress":[2,2]}\n{"ok":{"kind":"hand_track","report":{"frames_total":2}},"payload_bytes":5}\nabcde' >&3)sh");
  std::vector<std::size_t> seen;
  const JobOutcome out = executor.run(extraction(), [&](std::size_t done, std::size_t) { seen.push_back(done); });
  ASSERT_TRUE(out.ok) << out.error.dump();
  EXPECT_EQ(out.kind, "hand_track");
  EXPECT_EQ(out.payload, "abcde");
  EXPECT_EQ(out.report["frames_total"], 2);
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2}));
}

TEST(JobWorker, TheJobReachesTheWorkerAsOneLineThenItsContent) {
  // The worker echoes what it was sent back as its error message.
  JobExecutor executor = shell(R"sh(read job; printf '{"error":{"code":"x","message":"%s","field":null}}\n' "$(head -c 7)" >&3)sh");
  JobInput in;
  in.kind = "learn";
  in.content = "content";
  const JobOutcome out = executor.run(in, {});
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(message_of(out), "content");
}

TEST(JobWorker, AWorkerThatCrashesFailsItsJobNamingTheSignal) {
  const JobOutcome out = shell("kill -SEGV $$").run(extraction(), {});
  EXPECT_FALSE(out.ok);
  EXPECT_FALSE(out.interrupted);  // a crash is the recording's doing: not run again
  EXPECT_EQ(out.error["code"], "unusable_recording");
  EXPECT_NE(message_of(out).find("crashed its reader (SIGSEGV)"), std::string::npos) << message_of(out);
}

TEST(JobWorker, AWorkerKilledFromOutsideLeavesItsJobToRunAgain) {
  for (const char* signal : {"KILL", "TERM"}) {  // the OOM killer; a service manager stopping everything
    const JobOutcome out = shell(std::string("kill -") + signal + " $$").run(extraction(), {});
    EXPECT_FALSE(out.ok);
    EXPECT_TRUE(out.interrupted) << signal;
    EXPECT_NE(message_of(out).find(std::string("killed from outside (SIG") + signal + ")"), std::string::npos) << message_of(out);
  }
}

TEST(JobWorker, AWorkerIsInAProcessGroupOfItsOwn) {
  // A terminal's Ctrl-C reaches mimicd's group, which lets running jobs finish; not its workers.
  const JobOutcome out =
      shell(R"sh(printf '{"error":{"code":"x","message":"%s","field":null}}\n' "$(cut -d" " -f5 /proc/$$/stat)" >&3)sh")
          .run(extraction(), {});
  EXPECT_NE(message_of(out), std::to_string(::getpgrp()));
  EXPECT_FALSE(message_of(out).empty());
}

TEST(JobWorker, AWorkerPastItsCpuTimeIsStoppedAndItsJobFailed) {
  WorkerLimits limits;
  limits.cpu_seconds = 1;
  const JobOutcome out = shell("while :; do :; done", limits).run(extraction(), {});
  EXPECT_FALSE(out.ok);
  EXPECT_FALSE(out.interrupted);
  EXPECT_NE(message_of(out).find("more than the 1 s of CPU time"), std::string::npos) << message_of(out);
}

TEST(JobWorker, AWorkerThatEndsWithoutAnAnswerFailsItsJob) {
  const JobOutcome out = shell("exit 3").run(extraction(), {});
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.error["code"], "extraction_failed");
  EXPECT_NE(message_of(out).find("exit code 3"), std::string::npos) << message_of(out);
}

TEST(JobWorker, TheWorkerRunsUnderItsLimitsWithNoneOfOurDescriptors) {
  WorkerLimits limits;
  limits.address_space = 512ull << 20;
  limits.file_size = 64ull << 20;
  limits.open_files = 100;
  // A descriptor of ours (as a client's socket would be) must not reach the worker.
  const int ours = ::open("/dev/null", O_RDONLY);  // not O_CLOEXEC, like the sockets Asio opens
  ASSERT_GE(ours, 0);
  const JobOutcome out =
      shell(R"sh(printf '{"error":{"code":"x","message":"%s %s %s %s %s","field":null}}\n' "$(ulimit -v)" "$(ulimit -f)" )sh"
            R"sh("$(ulimit -n)" "$(ulimit -c)" "$(ls /proc/self/fd | wc -l)" >&3)sh",
            limits)
          .run(extraction(), {});
  ::close(ours);
  // ulimit -v and -f count KiB and 512-byte blocks; ls sees 0, 1, 2, 3 and its own directory.
#if defined(__SANITIZE_ADDRESS__)
  const bool sanitized = true;
#elif defined(__has_feature)
  const bool sanitized = __has_feature(address_sanitizer);
#else
  const bool sanitized = false;
#endif
  // The sanitized build's workers have no address-space limit (AddressSanitizer's shadow memory).
  const std::string address_space = sanitized ? "unlimited" : std::to_string((512ull << 20) / 1024);
  EXPECT_EQ(message_of(out), address_space + " " + std::to_string((64ull << 20) / 512) + " 100 0 5");
}
