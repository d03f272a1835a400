#pragma once
// Extraction: an RGB-D recording -> a HandTrack in the robot base frame, with a quality report
// (docs/hand-3d.md, docs/grasp.md).
//   per frame: landmarks (MediaPipe Hands, tracking mode; or given in the recording), the hand
//     nearest the previous one -> the 3D hand fit to the depth of all 21 landmarks (hand_fit)
//     -> wrist, the hand's opening, thumb-index distance
//   over the track: the orientation from the rigid palm fitted to every frame's image, depth and
//     MediaPipe's view, each weighed by its measured scatter (palm_fit) -> implausible frames (too
//     fast, not hand-shaped) become gaps, frames turned too fast orientation gaps -> gaps filled
//     or trimmed -> the grasp schedule (auto threshold, hysteresis, dwell) -> mean filter.
#include <functional>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hand_track.hpp"
#include "core/learn_params.hpp"
#include "learn/features/grasp_schedule.hpp"
#include "learn/features/hand/hand_fit.hpp"
#include "learn/features/track/track_jitter.hpp"
#include "learn/hands/hand_landmarker.hpp"
#include "learn/recording/recording.hpp"

namespace mimic {

struct ExtractionOptions {
  OrientationFeature orientation_feature = LearnParams::kDefaultOrientationFeature;
  GraspMeasure grasp_measure = GraspMeasure::closure;
  GraspOptions grasp;
  // The mean filter's window in frames; 1 keeps the raw features; unset: a third of a second in
  // the recording's frames (the paper's k = 10 at 30 fps; LearnParams::filter_window).
  std::optional<int> filter_window;
  double max_gap = 0.5;    // seconds
  double max_hand_speed = 3.0;  // m/s
  double max_hand_angular_speed = 10.0;  // rad/s
  HandFitOptions fit;
  // The depth measure of the grasp: fingertips sit on depth edges, so a low percentile prefers
  // the nearer (hand) cluster.
  DepthLookupOptions fingertip_depth{5, 13, 0.25, 0.25};
  std::optional<recording::HandChoice> hand;  // overrides the recording's choice
  static ExtractionOptions from(const LearnParams& p);
};

struct QualityReport {
  std::string layout;
  std::size_t frames_total = 0;
  std::size_t frames_with_hand = 0;   // the landmarker found the hand
  std::size_t frames_with_depth = 0;  // and enough landmarks had depths that agree
  std::size_t frames_kept = 0;        // and the frame was plausible
  std::size_t rejected_too_fast = 0;
  std::size_t rejected_not_hand_shaped = 0;
  std::size_t orientation_gaps = 0;   // frames kept whose hand turned too fast: orientation filled in
  bool palm_turned = false;           // the palm frame turned to face the fingers (palm_side.hpp)
  double landmarks_agreed_mean = 0;   // over frames with depth, of 21
  int landmarks_agreed_min = 0;
  std::size_t palm_detector_runs = 0;
  double longest_gap = 0;           // seconds
  // RMS second difference of the wrist over the same triples of consecutive kept frames, before
  // and after the mean filter (equal with filter_window 1).
  double jitter_raw_mm = 0;
  double jitter_filtered_mm = 0;
  // The hand's rotation between consecutive kept frames (degrees), median and largest, over the
  // same pairs before and after the mean filter (docs/hand-3d.md, "The quality report").
  TurnStats turn_raw_deg, turn_filtered_deg;
  // The palm fit's measured scatters (palm_fit.hpp): how much the orientation leaned on each evidence.
  double palm_pixel_sigma = 0, palm_depth_sigma_mm = 0, palm_shape_sigma_mm = 0, palm_view_sigma_deg = 0;
  std::string grasp_measure;
  double grasp_close_below = 0, grasp_open_above = 0;
  bool grasp_threshold_auto = false;
  std::size_t grasp_closes = 0;     // open -> closed transitions in the schedule
  double duration = 0;              // seconds, of the track
  nlohmann::json to_json() const;
};

// A recording with no usable hand; carries the report.
class ExtractionError : public InputError {
 public:
  ExtractionError(const std::string& message, QualityReport report)
      : InputError("recording", message), report_(std::move(report)) {}
  const QualityReport& report() const { return report_; }

 private:
  QualityReport report_;
};

struct ExtractionResult {
  HandTrack track;
  QualityReport report;
  HandTrack raw;  // the track before the mean filter (the same samples; for plots)
};

// The landmarker a recording needs (null when it gives its landmarks). It tracks two hands, so
// that a second (often spurious) hand is told apart from the followed one by where it is; while
// one is tracked it looks for a second on every kSecondHandSearchEvery-th frame only (the palm
// detector costs twice a landmark inference: at every frame extraction would run ~3x slower).
inline constexpr int kSecondHandSearchEvery = 10;
std::unique_ptr<hands::HandLandmarker> make_landmarker(const recording::FrameSource& source,
                                                       std::shared_ptr<const hands::HandModels> models,
                                                       int threads = 1);

// `landmarker` may be null when the recording gives its landmarks. `progress(done, total)` is
// called after each frame. Frames are decoded one or two ahead on a thread of their own.
ExtractionResult extract_hand_track(recording::FrameSource& source, hands::HandLandmarker* landmarker,
                                    const ExtractionOptions& options,
                                    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace mimic
