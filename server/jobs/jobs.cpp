#include "server/jobs/jobs.hpp"

#include <chrono>
#include <filesystem>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/json/json_text.hpp"
#include "server/jobs/learn_from_demos.hpp"
#include "server/jobs/version_documents.hpp"

namespace mimic::server {
namespace fs = std::filesystem;
namespace {

std::string error_doc(const std::string& code, const std::string& message, const std::string& field) {
  return dump_json(error_json(code, message, field));
}

// Runs a job's store side; a failure there is recorded on the job as {code, message, field}: bad
// input as `input_code`, a missing row as not_found, anything else as `failed_code`. (The work on
// the user's bytes reports its own failures, as its outcome.) A lease lost meanwhile
// (storage::Conflict from the store) is not the job's failure: the instance that holds it now
// finishes it, and it propagates to the runner.
template <class Body>
void recording_failures(const storage::Claimant& by, storage::SkillStore& store, std::int64_t job_id,
                        const char* input_code, const char* failed_code, Body&& body) {
  try {
    body();
  } catch (const storage::Conflict&) {
    throw;
  } catch (const InputError& e) {
    store.fail_job(by, job_id, error_doc(input_code, e.what(), e.field()));
  } catch (const storage::NotFound& e) {
    store.fail_job(by, job_id, error_doc("not_found", e.what(), ""));
  } catch (const storage::StoreError& e) {
    store.fail_job(by, job_id, error_doc(failed_code, e.kind() == storage::StoreError::Kind::full
                                                          ? "the database has no space left; nothing was stored"
                                                          : std::string("the database refused: ") + e.what(), ""));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimicd: job %lld: %s\n", static_cast<long long>(job_id), e.what());
    store.fail_job(by, job_id, error_doc(failed_code, "the job failed on an internal error (the server's log has the details)", ""));
  }
}

// A job's outcome that is not a success: the job runs again later when its worker was killed from
// outside (until the store's cap, --max-job-attempts, fails it), else it fails with the outcome's error.
bool record_failure(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store, const JobOutcome& out) {
  if (out.ok) return false;
  if (out.interrupted) store.retry_job(by, job.id);
  else store.fail_job(by, job.id, dump_json(out.error));
  return true;
}

}  // namespace

bool is_supported_format(const std::string& format) { return format == "csv" || format == "json" || format == "archive" || format == "bag"; }

void run_extract(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store, DataDir& data,
                 JobExecutor& executor) {
  recording_failures(by, store, job.id, "unusable_recording", "extraction_failed", [&] {
    const storage::DemoRow demo = store.demo(job.demo_id);
    const ScratchFolder scratch(data.scratch_dir(), "job-" + std::to_string(job.id));
    JobInput input;
    input.kind = "extract";
    input.format = demo.format;
    input.recording = data.recording_path(demo.recording_sha256, demo.format);
    input.scratch = scratch.path();
    input.params = job.params.value_or("{}");
    input.models_dir = executor.settings().models_dir;
    input.keep_free_bytes = executor.settings().keep_free_bytes;
    auto last = std::chrono::steady_clock::now();
    const JobOutcome out = executor.run(input, [&](std::size_t done, std::size_t total) {
      const auto now = std::chrono::steady_clock::now();
      if (done == total || now - last > std::chrono::milliseconds(250)) {
        store.set_progress(demo.id, static_cast<std::int64_t>(done), static_cast<std::int64_t>(total));
        last = now;
      }
    });
    if (record_failure(by, job, store, out)) return;
    const auto frames = out.report.value("frames_total", std::int64_t{0});
    store.set_progress(job.demo_id, frames, frames);
    store.finish_extraction(by, job.id, out.kind, out.payload, dump_json(out.report));
  });
}

void run_learn(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store, JobExecutor& executor) {
  recording_failures(by, store, job.id, "unlearnable", "learning_failed", [&] {
    if (job.demo_set) {  // several demos: one version with its distribution (docs/promp.md)
      const DemoSetJob in = demo_set_job(job, store);
      const JobOutcome out = executor.run(in.input, {});
      if (record_failure(by, job, store, out)) return;
      store.finish_learning(by, job.id, version_from_demos(job, in, out));
      return;
    }
    const storage::DemoRow demo = store.demo(job.demo_id);
    if (demo.status != storage::Status::done || !demo.content)
      throw InputError("demo", "demo " + std::to_string(demo.id) + " has no extracted content");
    JobInput input;
    input.kind = "learn";
    input.params = job.params.value_or("{}");
    input.content_kind = demo.content_kind.value_or("demonstration");
    input.content = *demo.content;
    const JobOutcome out = executor.run(input, {});
    if (record_failure(by, job, store, out)) return;
    // The worker's skill document, stored as it wrote it (its digest names the version).
    const Skill skill = skill_from_json(parse_json_text(out.payload, "skill"));
    const LearnParams params = learn_params_from_json(parse_json_text(input.params, "params"));
    storage::NewVersion v;
    v.demo_id = demo.id;
    v.params = to_json(skill.params).dump();
    v.params_digest = sha256_hex(to_json(params).dump());
    v.skill_json = out.payload;
    v.digest = sha256_hex(v.skill_json);
    v.quality = version_quality(skill).dump();
    v.lineage = dump_json(demo_lineage(demo));
    store.finish_learning(by, job.id, v);
  });
}

}  // namespace mimic::server
