// mimic track RECORDING [-o track.json] [--report] [extraction options]
// Extracts the hand track of an RGB-D recording without a server: MediaPipe Hands in tracking
// mode, depth, features, gaps, mean filter. Prints the quality report; a recording without a
// usable hand exits non-zero (with the report, under --report).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "client/cli_values.hpp"
#include "client/commands/commands.hpp"
#include "client/output.hpp"
#include "client/files.hpp"
#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/learn_params.hpp"
#include "learn/extraction/extraction.hpp"
#include "learn/recording/open_recording.hpp"
#include "learn/features/track/track_plot.hpp"

namespace mimic::cli {
namespace {

struct TrackOptions {
  std::string recording, output, plot, models_dir, hand, orientation_feature = "palm", grasp_threshold = "auto",
      grasp_measure;  // empty: closure, or shape with a fixed threshold
  bool report = false;
  int model_complexity = 1, threads = 1;
  std::optional<int> filter_window;  // unset: a third of a second in the recording's frames
  double max_gap = 0.5, grasp_dwell = 0.3, max_hand_speed = 3.0, max_hand_angular_speed = 10.0;
};

void print_summary(const QualityReport& r) {
  std::fprintf(stderr,
               "%s: %zu frames, hand in %zu, depth in %zu, kept %zu (too fast %zu, not hand-shaped %zu); "
               "landmarks agreed %.1f of 21; longest gap %.3f s; jitter %.2f -> %.2f mm; turn median %.1f -> %.1f deg, "
               "max %.1f -> %.1f deg (%zu orientation gap(s)); grasp (%s) %s below %.3f, %zu close(s); %.2f s\n",
               r.layout.c_str(), r.frames_total, r.frames_with_hand, r.frames_with_depth, r.frames_kept,
               r.rejected_too_fast, r.rejected_not_hand_shaped, r.landmarks_agreed_mean, r.longest_gap,
               r.jitter_raw_mm, r.jitter_filtered_mm, r.turn_raw_deg.median, r.turn_filtered_deg.median,
               r.turn_raw_deg.max, r.turn_filtered_deg.max, r.orientation_gaps, r.grasp_measure.c_str(),
               r.grasp_threshold_auto ? "auto" : "fixed", r.grasp_close_below, r.grasp_closes, r.duration);
}

// The track's options through the learning parameters' own parser and bounds (the same names
// and checks as `mimic learn` and the server), reported with the flag's name.
LearnParams track_params(const TrackOptions& o) {
  Json j = {{"orientation_feature", o.orientation_feature}, {"grasp_dwell", o.grasp_dwell},
            {"max_hand_speed", o.max_hand_speed}, {"max_hand_angular_speed", o.max_hand_angular_speed}, {"max_gap", o.max_gap}};
  if (!o.grasp_measure.empty()) j["grasp_measure"] = o.grasp_measure;
  const auto threshold = parse_grasp_threshold(o.grasp_threshold, "--grasp-threshold");
  j["grasp_threshold"] = threshold ? Json(*threshold) : Json("auto");
  if (o.filter_window) j["filter_window"] = *o.filter_window;
  try {
    return learn_params_from_json(j, {}, "");
  } catch (const InputError& e) {
    std::string flag = "--" + e.field();
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw InputError(flag, e.reason());
  }
}

void run(const TrackOptions& o) {
  if (o.threads < 1) throw InputError("--threads", "must be at least 1");
  ExtractionOptions options = ExtractionOptions::from(track_params(o));
  if (!o.hand.empty()) options.hand = recording::parse_hand_choice(o.hand, "--hand");

  const auto source = recording::open_recording(o.recording, std::filesystem::temp_directory_path().string());
  const auto landmarker =
      source->info().landmarks.empty()
          ? make_landmarker(*source,
                            hands::HandModels::load(o.models_dir, o.model_complexity == 0 ? hands::ModelComplexity::lite
                                                                                          : hands::ModelComplexity::full),
                            o.threads)
          : nullptr;
  try {
    const auto result = extract_hand_track(*source, landmarker.get(), options);
    print_summary(result.report);
    const std::string track = to_json(result.track).dump(1) + "\n";
    if (!o.output.empty()) write_file_atomically(o.output, track);
    if (!o.plot.empty())
      write_file_atomically(o.plot, track_plot_svg(result.raw, result.track, std::filesystem::path(o.recording).filename().string()));
    if (json_output()) {
      // One document: the report, and the track itself unless it went to a file.
      Json doc = {{"report", result.report.to_json()}, {"track", o.output.empty() ? Json(to_json(result.track)) : Json(o.output)}};
      print_json(doc);
    } else if (o.report) {
      std::cout << result.report.to_json().dump(1) << "\n";
    } else if (o.output.empty()) {
      std::cout << track;
    }
  } catch (const ExtractionError& e) {
    if (json_output()) print_json({{"report", e.report().to_json()}, {"track", nullptr}});
    else if (o.report) std::cout << e.report().to_json().dump(1) << "\n";
    throw;
  }
}

}  // namespace

void add_track(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  o->models_dir = hands::default_models_dir();
  CLI::App* cmd = app.add_subcommand("track", "Extract the hand track of an RGB-D recording (offline)");
  cmd->add_option("recording", o->recording, "Archive (zip, tar[.gz|.xz|.zst]) or folder of frames")->required();
  cmd->add_option("-o,--output", o->output, "Write the hand track JSON here (else to stdout)");
  cmd->add_flag("--report", o->report, "Print the quality report as JSON on stdout");
  cmd->add_option("--plot", o->plot, "Write an SVG: yaw, pitch, roll raw vs filtered, thumb-index distance, grasp");
  cmd->add_option("--hand", o->hand, "Hand to follow: largest, left or right (default: the recording's, else largest)");
  cmd->add_option("--filter-window", o->filter_window,
                  "Mean filter window k in frames (1: raw; default: a third of a second, the paper's 10 at 30 fps)");
  cmd->add_option("--grasp-threshold", o->grasp_threshold,
                  "The grasp measure's value below which the hand grasps (m of thumb-index distance; the opening "
                  "with --grasp-measure closure), or auto (from this demonstration)")->capture_default_str();
  cmd->add_option("--grasp-measure", o->grasp_measure,
                  "closure (the whole hand's; default), shape (thumb-index in MediaPipe's metric hand; default with a "
                  "fixed --grasp-threshold) or depth (thumb-index by depth, the paper's)");
  cmd->add_option("--grasp-dwell", o->grasp_dwell, "A close or release held shorter (s) is ignored")->capture_default_str();
  cmd->add_option("--max-hand-speed", o->max_hand_speed, "A frame whose wrist moves faster (m/s) is a gap")->capture_default_str();
  cmd->add_option("--max-hand-angular-speed", o->max_hand_angular_speed,
                  "A frame whose hand turns faster (rad/s) has its orientation filled in from its neighbours'")->capture_default_str();
  cmd->add_option("--max-gap", o->max_gap, "Longest gap (s) filled by interpolation")->capture_default_str();
  cmd->add_option("--orientation-feature", o->orientation_feature, "palm or paper (in a pinch, paper's formula is ill-conditioned)")->capture_default_str();
  cmd->add_option("--models-dir", o->models_dir, "MediaPipe Hands models (MIMIC_MODELS_DIR)")->capture_default_str();
  cmd->add_option("--model-complexity", o->model_complexity, "0: lite models, 1: full models")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Threads per model")->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace mimic::cli
