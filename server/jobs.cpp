#include "server/jobs.hpp"

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/json_codec.hpp"
#include "learn/dmp/fit.hpp"
#include "learn/features/learn_from.hpp"
#include "learn/extraction/extraction.hpp"
#include "learn/recording/open_recording.hpp"
#include "core/demonstration_csv.hpp"
#include "server/api.hpp"

namespace mimic::server {
namespace {

std::string error_doc(const std::string& code, const std::string& message, const std::string& field) {
  return dump_json(error_json(code, message, field));
}


Json demonstration_report(const Demonstration& d, const char* source) {
  return {{"source", source},
          {"frames_total", d.size()},
          {"frames_with_hand", d.size()},
          {"duration", d.t.back() - d.t.front()}};
}

// Runs a job's body; a failure is recorded on the job as {code, message, field}: bad input as
// `input_code`, a missing row as not_found, anything else as `failed_code`.
// A lease lost meanwhile (storage::Conflict from the store) is not the job's failure: the
// instance that holds it now finishes it, and it propagates to the runner.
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
  } catch (const std::exception& e) {
    store.fail_job(by, job_id, error_doc(failed_code, e.what(), ""));
  }
}

}  // namespace

bool is_supported_format(const std::string& format) { return format == "csv" || format == "json" || format == "archive" || format == "bag"; }

std::shared_ptr<const hands::HandModels> HandModelsProvider::get() {
  std::lock_guard lock(mutex_);
  if (!models_) models_ = hands::HandModels::load(dir_, hands::ModelComplexity::full);
  return models_;
}

namespace {

// An RGB-D recording (archive of frames or RealSense .bag) -> a raw hand track (the mean filter is applied per skill version,
// with that version's filter_window), progress written as frames are done.
ExtractionResult extract_archive_recording(const std::string& path, std::int64_t demo_id, storage::SkillStore& store,
                                           DataDir& data, HandModelsProvider& models, const LearnParams& params) {
  const auto source = recording::open_recording(path, data.scratch_dir());
  const auto landmarker = source->info().landmarks.empty() ? make_landmarker(*source, models.get()) : nullptr;
  ExtractionOptions options = ExtractionOptions::from(params);
  options.filter_window = 1;
  auto last = std::chrono::steady_clock::now();
  return extract_hand_track(*source, landmarker.get(), options, [&](std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done == total || now - last > std::chrono::milliseconds(250)) {
      store.set_progress(demo_id, static_cast<std::int64_t>(done), static_cast<std::int64_t>(total));
      last = now;
    }
  });
}

}  // namespace

void run_extract(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store, DataDir& data,
                 HandModelsProvider& models) {
  recording_failures(by, store, job.id, "unusable_recording", "extraction_failed", [&] {
    const storage::DemoRow demo = store.demo(job.demo_id);
    const std::string path = data.recording_path(demo.recording_sha256, demo.format);
    std::string kind, content;
    Json report;
    if (demo.format == "csv") {
      std::ifstream in(path, std::ios::binary);
      const Demonstration d = read_demonstration_csv(in);
      validate_demonstration(d);
      kind = "demonstration";
      content = to_json(d).dump();
      report = demonstration_report(d, "trajectory_csv");
    } else if (demo.format == "json") {
      Json j;
      try {
        j = Json::parse(read_stored_file(path));
      } catch (const Json::exception& e) {  // parse_error, or out_of_range (1e400)
        throw InputError("body", std::string("is not valid JSON: ") + e.what());
      }
      const std::string doc_kind = j.is_object() && j.contains("kind") && j["kind"].is_string() ? j["kind"].get<std::string>() : "";
      if (doc_kind == "hand_track") {
        const HandTrack t = hand_track_from_json(j);
        std::size_t valid = 0;
        for (const auto& s : t.samples) valid += s.valid;
        if (valid < 2) throw InputError("samples", "the hand is seen in fewer than 2 frames; nothing to learn from");
        kind = "hand_track";
        content = to_json(t).dump();
        report = {{"source", "hand_track"},
                  {"frames_total", t.samples.size()},
                  {"frames_with_hand", valid},
                  {"duration", t.samples.back().t - t.samples.front().t}};
      } else if (doc_kind == "demonstration") {
        const Demonstration d = demonstration_from_json(j);
        validate_demonstration(d);
        kind = "demonstration";
        content = to_json(d).dump();
        report = demonstration_report(d, "demonstration_json");
      } else {
        throw InputError("kind", "a JSON recording must be a hand_track or a demonstration document");
      }
    } else if (demo.format == "archive" || demo.format == "bag") {
      try {
        // The track is extracted once, with the parameters the upload asked to learn with (its
        // orientation feature, grasp measure, hand speed); a version asking for another feature
        // later is refused with a clear error, other grasp thresholds re-run the schedule.
        const LearnParams params = learn_params_from_json(Json::parse(job.params.value_or("{}")));
        const auto result = extract_archive_recording(path, demo.id, store, data, models, params);
        kind = "hand_track";
        content = to_json(result.track).dump();
        report = result.report.to_json();
      } catch (const ExtractionError& e) {
        // The report says what was found (frames, hands, depth) next to why it is not enough.
        Json doc = error_json("unusable_recording", e.what(), e.field());
        doc["report"] = e.report().to_json();
        store.fail_job(by, job.id, dump_json(doc));
        return;
      }
    } else {
      throw InputError("format", "recordings in format '" + demo.format + "' cannot be read by this build");
    }
    const auto frames = report["frames_total"].get<std::int64_t>();
    store.set_progress(job.demo_id, frames, frames);
    store.finish_extraction(by, job.id, kind, content, report.dump());
  });
}

void run_learn(const storage::Claimant& by, const storage::JobRow& job, storage::SkillStore& store) {
  recording_failures(by, store, job.id, "unlearnable", "learning_failed", [&] {
    const storage::DemoRow demo = store.demo(job.demo_id);
    if (demo.status != storage::Status::done || !demo.content)
      throw InputError("demo", "demo " + std::to_string(demo.id) + " has no extracted content");
    const LearnParams params = learn_params_from_json(Json::parse(job.params.value_or("{}")));
    const Json content = Json::parse(*demo.content);
    const Skill skill = *demo.content_kind == "hand_track" ? learn_from_track(hand_track_from_json(content), params)
                                                           : learn_from_trajectory(demonstration_from_json(content), params);
    storage::NewVersion v;
    v.demo_id = demo.id;
    v.params = to_json(skill.params).dump();
    v.params_digest = sha256_hex(to_json(params).dump());
    v.skill_json = to_json(skill).dump();
    v.digest = sha256_hex(v.skill_json);
    Json quality = to_json(skill.quality);
    quality["demo_samples"] = skill.demo_samples;
    quality["tau"] = skill.tau;
    v.quality = quality.dump();
    v.lineage = dump_json(Json{{"demo_id", demo.id}, {"demo_name", demo.name}, {"recording_sha256", demo.recording_sha256}});
    store.finish_learning(by, job.id, v);
  });
}

}  // namespace mimic::server
