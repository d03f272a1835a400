#pragma once
// A job's work on a user's bytes, apart from the store: extraction (a stored recording -> a
// demonstration or hand track and its report) and learning (a demo's content + params -> a skill
// document). mimicd runs it in a worker process of its own (server/jobs/job_worker.hpp), so a reader
// that crashes, or a recording that asks for too much memory or CPU, costs that job alone
// (docs/reliability.md#hostile-input). Every failure becomes an error document {code, message,
// field[, report]} that names the problem, never the machine: no absolute paths, pids, library
// source paths or exception type names.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

#include "core/json/json_text.hpp"
#include "learn/hands/hand_models.hpp"

namespace mimic::server {

using Json = nlohmann::json;

// A failed job's or demo's error as stored and served: {code, message, field}.
inline Json error_json(const std::string& code, const std::string& message, const std::string& field) {
  Json e = {{"code", code}, {"message", message}};
  e["field"] = field.empty() ? Json(nullptr) : Json(field);
  return e;
}

// The MediaPipe Hands models, loaded by the first job that needs them and then shared. A failed
// load (missing models) fails that job with the error naming the file and is tried again next time.
class HandModelsProvider {
 public:
  explicit HandModelsProvider(std::string dir) : dir_(std::move(dir)) {}
  std::shared_ptr<const hands::HandModels> get();

 private:
  std::string dir_;
  std::mutex mutex_;
  std::shared_ptr<const hands::HandModels> models_;
};

// What a demo's content may hold, checked at extraction (so no version can be learned from, and no
// export carry, values a trajectory cannot serve): positions within 10 m of the base (the
// trajectory requests' own bound), at most an hour, and a bounded number of samples.
struct DemoLimits {
  // Learning reproduces a demo at its own rate, at most RolloutRequest::max_samples samples (a
  // longer one fails there, later and less clearly): 100 s at 1 kHz, 55 minutes at 30 Hz.
  std::size_t max_samples = 100'000;
  double max_duration = 3600;         // seconds: the longest trajectory a request may ask for
  std::uint64_t max_json_bytes = 128ull << 20;  // a JSON recording, parsed whole
};

struct JobInput {
  // "extract", "learn", "learn_demos" (several demos, server/jobs/learn_from_demos.hpp) or "frames"
  // (a recording's frame cache, server/data/demo_frames.hpp)
  std::string kind;
  std::string params = "{}";        // the learning parameters (JSON)
  // extract:
  std::string format;               // csv, json, archive, bag
  std::string recording;            // the stored file
  std::string scratch;              // a folder of this job's own, for unpacked archives
  std::string models_dir;
  std::uint64_t keep_free_bytes = 0;  // --min-free-space, held while archives unpack
  std::string frames_dir;           // frames: the folder to write the cache into
  // learn:
  std::string content_kind;         // "hand_track" or "demonstration"
  std::string content;              // the demo's content (JSON); learn_demos: every demo's
  bool exclude_outliers = false;    // learn_demos

  nlohmann::json header() const;    // every field but `content` (sent apart, as raw bytes)
  static JobInput from_header(const nlohmann::json& j);
};

struct JobOutcome {
  bool ok = false;
  // extract: the content's kind, the content (JSON text) and the report; learn: the skill document.
  std::string kind;
  std::string payload;
  nlohmann::json report;
  nlohmann::json error;  // when !ok: {code, message, field[, report]}
  // The worker was killed from outside (SIGKILL: the kernel's OOM killer, an operator): nothing
  // says the job is at fault, so it may run again (within the attempt cap, storage/skill_store.hpp).
  bool interrupted = false;
};

// A folder of a job's own under the scratch space, removed with everything in it when the job
// ends, however its worker ended.
class ScratchFolder {
 public:
  ScratchFolder(const std::string& scratch, const std::string& name);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Called as extraction proceeds: frames done of total.
using JobProgress = std::function<void(std::size_t done, std::size_t total)>;

// Does the job. Never throws: every failure is an outcome with its error document.
JobOutcome do_job(const JobInput& input, HandModelsProvider& models, const JobProgress& progress, const DemoLimits& limits = {});

// An error document for a job that failed outside do_job (a worker that died, a job interrupted
// too often): {code, message, field: null}.
nlohmann::json job_error(const std::string& code, const std::string& message);

}  // namespace mimic::server
