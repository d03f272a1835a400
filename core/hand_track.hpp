#pragma once
// HandTrack: the hand of one demonstration, one sample per camera frame, in the robot base frame.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/learn_params.hpp"
#include "core/geometry/rotation.hpp"

namespace mimic {

// Why a frame holds no observed hand (docs/hand-3d.md): the landmarker found none; too few
// landmarks had depths that agree; the wrist would have moved faster than a hand can; the fitted
// hand's size disagrees with the rest of the demonstration.
enum class GapReason { none, no_hand, no_depth, too_fast, not_hand_shaped };
const char* to_string(GapReason r);
GapReason parse_gap_reason(const std::string& s, const std::string& field);

using HandJoints = std::array<Vec3, 21>;  // MediaPipe's 21 landmarks, metres

struct HandSample {
  double t = 0;              // seconds since the first frame
  Vec3 wrist = Vec3::Zero();  // metres, base frame: the skin over the wrist the camera sees
  Quat hand = Quat::Identity();     // the orientation: the one fact the next two are read from
  EulerYpr euler;                   // of `hand` (the paper's Fig. 3 a-c), unwrapped over time
  double thumb_index = 0;           // |thumb tip - index tip|, metres (shape: metric; else by depth)
  // The four fingers' opening, 1 - mean joint flexion / 90 deg, in MediaPipe's metric hand
  // (hand_features.hpp); none without world landmarks.
  std::optional<double> hand_opening;
  bool grasp = false;               // the grasp schedule's flag (threshold, hysteresis, dwell)
  bool valid = false;               // false: no hand observed in this frame (a gap)
  bool interpolated = false;        // true: filled in across a short gap
  // true: observed, but its hand turned faster than a hand can from the frames around it, so its
  // orientation was filled in from theirs (an orientation gap; docs/hand-3d.md).
  bool orientation_interpolated = false;
  GapReason gap = GapReason::none;  // on gaps and interpolated samples: why nothing was observed
  std::optional<HandJoints> landmarks;  // joint centres, base frame (tracks from before v2: none)
  int landmarks_agreed = 0;         // landmarks whose depth agreed with the fitted hand
  double hand_scale = 1;            // image size at the fitted depth / MediaPipe's metric size

  Quat gripper() const { return gripper_from_hand(hand); }  // the paper's q_d = q_h q_y(pi/2)
  // The value the grasp schedule reads for `measure`: the opening for closure (NaN without one),
  // else the thumb-index distance.
  double grasp_signal(GraspMeasure measure) const;
};

struct HandTrack {
  std::vector<HandSample> samples;
  OrientationFeature orientation_feature = OrientationFeature::paper;  // how `hand` was computed
  GraspMeasure grasp_measure = GraspMeasure::depth;  // what the grasp schedule read (grasp_signal)
  double grasp_threshold = 0.10;              // closes below (resolved when chosen automatically)
  double grasp_release_threshold = 0.10;      // reopens above
  bool grasp_threshold_auto = false;          // the thresholds came from this demonstration
  int filter_window = 1;  // mean-filter window already applied (1: raw features)
};

// Unwraps the euler angles of the samples that carry an orientation (observed or filled in) along
// the track: no jump of 2 pi between them, so the paper's angles filter and plot as curves.
void unwrap_euler(HandTrack& track);
// The hand's Z-Y-X angles (pitch in [-pi/2, pi/2]), each taking the whole turn nearest `near`'s.
EulerYpr euler_near(const Quat& hand, const EulerYpr& near);

// The camera's frame period: the median spacing of the samples' times (0 with fewer than two).
double frame_period(const HandTrack& track);

}  // namespace mimic
