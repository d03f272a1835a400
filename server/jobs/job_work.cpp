#include "server/jobs/job_work.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>
#include <random>
#include <utility>

#include "core/csv/csv.hpp"
#include "core/csv/demonstration_csv.hpp"
#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/json/json_text.hpp"
#include "learn/dmp/fit.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/extraction/extraction.hpp"
#include "learn/features/learn_from.hpp"
#include "learn/recording/open_recording.hpp"
#include "server/data/data_dir.hpp"
#include "server/data/demo_frames.hpp"
#include "server/jobs/learn_from_demos.hpp"

namespace mimic::server {
namespace fs = std::filesystem;

std::shared_ptr<const hands::HandModels> HandModelsProvider::get() {
  std::lock_guard lock(mutex_);
  if (!models_) models_ = hands::HandModels::load(dir_, hands::ModelComplexity::full);
  return models_;
}

nlohmann::json job_error(const std::string& code, const std::string& message) { return error_json(code, message, ""); }

Json JobInput::header() const {
  return {{"kind", kind},         {"params", params},         {"format", format},
          {"recording", recording}, {"scratch", scratch},     {"models_dir", models_dir},
          {"keep_free_bytes", keep_free_bytes}, {"frames_dir", frames_dir}, {"content_kind", content_kind},
          {"exclude_outliers", exclude_outliers}, {"content_bytes", content.size()}};
}

JobInput JobInput::from_header(const Json& j) {
  JobInput in;
  in.kind = j.at("kind").get<std::string>();
  in.params = j.at("params").get<std::string>();
  in.format = j.at("format").get<std::string>();
  in.recording = j.at("recording").get<std::string>();
  in.scratch = j.at("scratch").get<std::string>();
  in.models_dir = j.at("models_dir").get<std::string>();
  in.keep_free_bytes = j.at("keep_free_bytes").get<std::uint64_t>();
  in.frames_dir = j.at("frames_dir").get<std::string>();
  in.content_kind = j.at("content_kind").get<std::string>();
  in.exclude_outliers = j.value("exclude_outliers", false);
  return in;
}

ScratchFolder::ScratchFolder(const std::string& scratch, const std::string& name) {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  path_ = scratch + "/" + name + "-" + std::to_string(rng());
  fs::create_directories(path_);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

namespace {

constexpr double kMaxCoordinate = RolloutRequest::kMaxCoordinate;  // metres, as trajectory requests

void replace_all(std::string& s, const std::string& what, const std::string& with) {
  if (what.empty()) return;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size())) s.replace(at, what.size(), with);
}

// A reader's message without the machine's paths: some name the file they were given.
std::string without_paths(std::string message, const JobInput& in) {
  replace_all(message, in.scratch + "/", "");
  replace_all(message, in.scratch, "the unpacked recording");
  replace_all(message, in.recording, "the recording");
  replace_all(message, in.models_dir, "the models folder");
  return message;
}

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // the shortest text that reads back as v
  return std::string(buf, r.ptr);
}

// The demonstration document of core/json/json_codec.hpp, written straight from the samples: a
// document tree of a long demonstration would take several times its text.
std::string demonstration_json_text(const Demonstration& d) {
  std::string out = R"({"kind":"demonstration","schema_version":1,"t":[)";
  out.reserve(d.size() * 96);
  const auto list = [&](auto&& item) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (i) out += ',';
      item(i);
    }
    out += ']';
  };
  list([&](std::size_t i) { out += number_text(d.t[i]); });
  out += R"(,"position":[)";
  list([&](std::size_t i) {
    const Vec3& p = d.position[i];
    out += '[' + number_text(p.x()) + ',' + number_text(p.y()) + ',' + number_text(p.z()) + ']';
  });
  out += R"(,"orientation":[)";
  list([&](std::size_t i) {
    const Quat& q = d.orientation[i];
    out += '[' + number_text(q.w()) + ',' + number_text(q.x()) + ',' + number_text(q.y()) + ',' + number_text(q.z()) + ']';
  });
  out += R"(,"grip":[)";
  list([&](std::size_t i) { out += number_text(d.grip[i]); });
  out += '}';
  return out;
}

Json demonstration_report(const Demonstration& d, const char* source) {
  return {{"source", source},
          {"frames_total", d.size()},
          {"frames_with_hand", d.size()},
          {"duration", d.t.back() - d.t.front()}};
}

void check_sample_count(std::size_t n, const DemoLimits& limits, const std::string& field) {
  if (n > limits.max_samples)
    throw InputError(field, "has " + std::to_string(n) + " samples; a demonstration may have at most " +
                                std::to_string(limits.max_samples) + " (downsample it)");
}

void check_duration(double first, double last, const DemoLimits& limits, const std::string& field) {
  if (last - first > limits.max_duration)
    throw InputError(field, "the demonstration lasts " + number_text(last - first) + " s; at most " +
                                number_text(limits.max_duration) + " s is learned");
}

// The first coordinate past the bound, by its axis; -1 when none.
int axis_out_of_range(const Vec3& p) {
  for (int a = 0; a < 3; ++a)
    if (!(std::abs(p[a]) <= kMaxCoordinate)) return a;
  return -1;
}

std::string out_of_range(const Vec3& p, int axis) {
  static const char* const kAxes[] = {"x", "y", "z"};
  return std::string(kAxes[axis]) + " is " + number_text(p[axis]) + " m; positions must lie within " +
         number_text(kMaxCoordinate) + " m of the robot's base";
}

// `field_of(i, axis)` names sample i's coordinate `axis` (x, y, z) where the user wrote it.
template <class FieldOf>
void check_demonstration(const Demonstration& d, const DemoLimits& limits, FieldOf&& field_of) {
  check_sample_count(d.size(), limits, "demo");
  check_duration(d.t.front(), d.t.back(), limits, field_of(d.size() - 1, -1));
  for (std::size_t i = 0; i < d.size(); ++i)
    if (const int a = axis_out_of_range(d.position[i]); a >= 0) throw InputError(field_of(i, a), out_of_range(d.position[i], a));
}

void check_track(const HandTrack& t, const DemoLimits& limits) {
  check_sample_count(t.samples.size(), limits, "samples");
  if (t.samples.empty()) return;
  check_duration(t.samples.front().t, t.samples.back().t, limits, "samples[" + std::to_string(t.samples.size() - 1) + "].t");
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const HandSample& s = t.samples[i];
    if (!s.valid && !s.interpolated) continue;
    const std::string at = "samples[" + std::to_string(i) + "]";
    if (const int a = axis_out_of_range(s.wrist); a >= 0) throw InputError(at + ".wrist", out_of_range(s.wrist, a));
    if (s.landmarks)
      for (std::size_t k = 0; k < s.landmarks->size(); ++k)
        if (const int a = axis_out_of_range((*s.landmarks)[k]); a >= 0)
          throw InputError(at + ".landmarks[" + std::to_string(k) + "]", out_of_range((*s.landmarks)[k], a));
  }
}

// A CSV's data rows as its reader takes them (blank lines, '#' comments and the header skipped),
// read in pieces: `row(line_number)` for each; it returns false to stop.
template <class Row>
void csv_data_rows(const std::string& path, Row&& row) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t n = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++n;
    const auto t = csv::trim(line);
    if (t.empty() || t.front() == '#') continue;
    if (std::exchange(first, false) && !csv::number(csv::split(t)[0])) continue;  // the header
    if (!row(n)) return;
  }
}

// A file of more rows than a demonstration may have is refused before it is parsed.
std::size_t csv_rows(const std::string& path) {
  std::size_t rows = 0;
  csv_data_rows(path, [&](std::size_t) { return ++rows, true; });
  return rows;
}

// The line of a CSV holding sample `sample` (0-based), for errors that name where to look.
std::size_t csv_line_of(const std::string& path, std::size_t sample) {
  std::size_t seen = 0, at = 0;
  csv_data_rows(path, [&](std::size_t line) { return at = line, seen++ < sample; });
  return at;
}

JobOutcome extracted(std::string kind, std::string content, Json report) {
  JobOutcome out;
  out.ok = true;
  out.kind = std::move(kind);
  out.payload = std::move(content);
  out.report = std::move(report);
  return out;
}

JobOutcome extract_csv(const JobInput& in, const DemoLimits& limits) {
  check_sample_count(csv_rows(in.recording), limits, "demo");
  std::ifstream file(in.recording, std::ios::binary);
  const Demonstration d = read_demonstration_csv(file);
  validate_demonstration(d);
  const auto axis_name = [](int a) { return a < 0 ? std::string("t") : std::string(1, "xyz"[a]); };
  check_demonstration(d, limits, [&](std::size_t i, int a) {
    return "line " + std::to_string(csv_line_of(in.recording, i)) + ", column " + axis_name(a);
  });
  return extracted("demonstration", demonstration_json_text(d), demonstration_report(d, "trajectory_csv"));
}

JobOutcome extract_json(const JobInput& in, const DemoLimits& limits) {
  std::error_code ec;
  const auto size = fs::file_size(in.recording, ec);
  if (!ec && size > limits.max_json_bytes)
    throw InputError("body", "is " + std::to_string(size >> 20) + " MiB; a JSON recording may have at most " +
                                 std::to_string(limits.max_json_bytes >> 20) + " MiB (send a long demonstration as CSV)");
  Json j = parse_json_text(read_stored_file(in.recording), "body");
  const std::string doc_kind = j.is_object() && j.contains("kind") && j["kind"].is_string() ? j["kind"].get<std::string>() : "";
  if (doc_kind == "hand_track") {
    const HandTrack t = hand_track_from_json(j);
    j = nullptr;  // the document tree goes before the content is written
    std::size_t valid = 0;
    for (const auto& s : t.samples) valid += s.valid;
    if (valid < 2) throw InputError("samples", "the hand is seen in fewer than 2 frames; nothing to learn from");
    check_track(t, limits);
    return extracted("hand_track", to_json(t).dump(),
                     {{"source", "hand_track"},
                      {"frames_total", t.samples.size()},
                      {"frames_with_hand", valid},
                      {"duration", t.samples.back().t - t.samples.front().t}});
  }
  if (doc_kind == "demonstration") {
    const Demonstration d = demonstration_from_json(j);
    j = nullptr;
    validate_demonstration(d);
    check_demonstration(d, limits, [](std::size_t i, int a) {
      return a < 0 ? "t[" + std::to_string(i) + "]" : "position[" + std::to_string(i) + "][" + std::to_string(a) + "]";
    });
    return extracted("demonstration", demonstration_json_text(d), demonstration_report(d, "demonstration_json"));
  }
  throw InputError("kind", "a JSON recording must be a hand_track or a demonstration document");
}

// An RGB-D recording (archive of frames or RealSense .bag) -> a raw hand track (the mean filter is
// applied per skill version, with that version's filter_window). The track is extracted once,
// with the parameters the upload asked to learn with (its orientation feature, grasp measure, hand
// speed); a version asking for another feature later is refused with a clear error, other grasp
// thresholds re-run the schedule.
JobOutcome extract_recording(const JobInput& in, HandModelsProvider& models, const JobProgress& progress, const DemoLimits& limits) {
  const LearnParams params = learn_params_from_json(parse_json_text(in.params, "params"));
  recording::ArchiveLimits archive_limits;
  archive_limits.keep_free_bytes = in.keep_free_bytes;
  const auto source = recording::open_recording(in.recording, in.scratch, archive_limits);
  const auto landmarker = source->info().landmarks.empty() ? make_landmarker(*source, models.get()) : nullptr;
  ExtractionOptions options = ExtractionOptions::from(params);
  options.filter_window = 1;
  const ExtractionResult result = extract_hand_track(*source, landmarker.get(), options, progress);
  check_track(result.track, limits);
  return extracted("hand_track", to_json(result.track).dump(), result.report.to_json());
}

JobOutcome learn(const JobInput& in) {
  const LearnParams params = learn_params_from_json(parse_json_text(in.params, "params"));
  Json content = parse_json_text(in.content, "content");
  Skill skill;
  if (in.content_kind == "hand_track") {
    const HandTrack track = hand_track_from_json(content);
    content = nullptr;
    skill = learn_from_track(track, params);
  } else {
    const Demonstration demo = demonstration_from_json(content);
    content = nullptr;
    skill = learn_from_trajectory(demo, params);
  }
  JobOutcome out;
  out.ok = true;
  out.kind = "skill";
  out.payload = to_json(skill).dump();
  return out;
}

}  // namespace

JobOutcome do_job(const JobInput& in, HandModelsProvider& models, const JobProgress& progress, const DemoLimits& limits) {
  const bool learning = in.kind == "learn" || in.kind == "learn_demos";
  const char* input_code = learning ? "unlearnable" : "unusable_recording";
  JobOutcome out;
  try {
    if (in.kind == "learn") return learn(in);
    if (in.kind == "learn_demos") return learn_from_demos(in);
    if (in.kind == "frames") {
      write_frame_cache(in.recording, in.scratch, in.frames_dir);
      JobOutcome done;
      done.ok = true;
      done.kind = "frames";
      return done;
    }
    if (in.format == "csv") return extract_csv(in, limits);
    if (in.format == "json") return extract_json(in, limits);
    if (in.format == "archive" || in.format == "bag") return extract_recording(in, models, progress, limits);
    throw InputError("format", "recordings in format '" + in.format + "' cannot be read by this build");
  } catch (const ExtractionError& e) {
    // The report says what was found (frames, hands, depth) next to why it is not enough.
    out.error = error_json("unusable_recording", without_paths(e.what(), in), e.field());
    out.error["report"] = e.report().to_json();
  } catch (const InputError& e) {
    out.error = error_json(input_code, without_paths(e.what(), in), e.field());
  } catch (const std::bad_alloc&) {
    out.error = job_error(input_code, std::string(learning ? "learning from this demo" : "reading this recording") +
                                          " needs more memory than a job may use (mimicd --worker-memory)");
  } catch (const fs::filesystem_error& e) {
    std::fprintf(stderr, "mimicd: job: %s\n", e.what());
    out.error = job_error(learning ? "learning_failed" : "extraction_failed",
                          "the job could not use its scratch space: " + e.code().message());
  } catch (const std::exception& e) {
    // A decoder's or library's own failure (OpenCV's names its source file): the log has it whole.
    std::fprintf(stderr, "mimicd: job: %s\n", e.what());
    out.error = job_error(learning ? "learning_failed" : "extraction_failed",
                          learning ? "learning failed on an internal error (the server's log has the details)"
                                   : "a decoder failed on this recording (the server's log has the details)");
  }
  return out;
}

}  // namespace mimic::server
