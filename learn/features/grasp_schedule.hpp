#pragma once
// The grasp signal of a demonstration (docs/grasp.md): the grasp measure over time (the hand's
// opening, or the thumb-index distance) -> closed/open. A fixed threshold (the paper's 0.10 m,
// optional hysteresis), or by default one that adapts to the demonstration: a split between its
// open and closed levels (two classes of the observed values, Otsu's criterion), bounded, with
// hysteresis above it. Then a close or release held for less than `dwell` seconds is ignored (a
// blurred frame, a finger hidden by the object); a state at either end of the recording is kept,
// since the recording cuts it short. On a track with the automatic threshold, each close then
// moves to where the hand's grip is made (close_where_the_grip_is_made).
#include <optional>
#include <span>
#include <vector>

#include "core/hand_track.hpp"
#include "core/learn_params.hpp"

namespace mimic {

// The automatic threshold's levels, in a measure's own unit (docs/grasp.md, "The levels").
struct GraspLevels {
  double threshold_min, threshold_max;  // bounds of the split
  double min_separation;  // two classes whose means are closer than this are one: one grip throughout
  double constant_split;  // a demonstration with one grip throughout is closed when its median is below
  // The grasp closes once the measure has fallen this fraction of the way from the open class's
  // mean toward the closed one's.
  double close_fraction;
  double max_hysteresis;  // the reopening threshold lies a fifth of the gap above, at most this
};
// The thumb-index distance (shape, depth; metres): a closed hand's tips are at least 1.5 cm apart
// around an object, an open hand's at most 12 cm; 0.35: docs/grasp.md (0.5 closes synthesized
// pinches 2 frames late; 0.2-0.4 meet both the real and the synthesized recordings' transitions).
inline constexpr GraspLevels kDistanceLevels{0.015, 0.12, 0.025, 0.05, 0.35, 0.01};
// The hand's opening (closure; 1 - mean joint flexion / 90 deg): from the hand's anatomy, not from
// recordings (docs/grasp.md): the loosest whole-hand grasp (fingers from rest, mean flexion 15 deg,
// around a 10 cm object, 30 deg) changes it by 0.16, half of that separates two grips; a hand at
// rest has its fingers flexed about 25 deg (0.72), around a 10 cm object at least 30 (0.67): one
// grip throughout is closed below 0.65; the opening is linear in the joint angles, so the midpoint
// of the two levels is the middle of the closing motion.
inline constexpr GraspLevels kOpeningLevels{0.1, 0.9, 0.08, 0.65, 0.35, 0.03};
const GraspLevels& grasp_levels(GraspMeasure measure);

struct GraspOptions {
  std::optional<double> threshold;  // the measure's unit; unset: auto
  std::optional<double> release;    // with a fixed threshold: reopen above this
  double dwell = 0.3;               // seconds
  GraspLevels levels = kDistanceLevels;  // of the automatic threshold
  static GraspOptions from(const LearnParams& p) {
    return {p.grasp_threshold, p.grasp_release_threshold, p.grasp_dwell, grasp_levels(p.grasp_measure_or_default())};
  }
};

struct GraspSchedule {
  std::vector<bool> closed;
  double close_below = 0, open_above = 0;  // the thresholds used
  bool automatic = false;
};

// `observed[i]` marks the samples whose measure was observed (the others, interpolated across
// gaps, follow the hysteresis but do not decide the automatic threshold).
GraspSchedule grasp_schedule(std::span<const double> t, std::span<const double> distance,
                             std::span<const bool> observed, const GraspOptions& options);

// The schedule of a (gap-filled) track's grasp signal (HandSample::grasp_signal of its
// grasp_measure, with that measure's levels): sets every sample's grasp flag and the track's
// thresholds. Used by extraction, and again when a skill is learned with other params.
GraspSchedule apply_grasp_schedule(HandTrack& track, const GraspOptions& options);

// Each open -> closed transition of `closed` moved later, to where the hand's grip is made
// (docs/grasp.md, "When the gripper closes"): the threshold is crossed mid-closing, while the hand
// still closes round the object and sinks onto it; a parallel gripper grips at once, so closing
// there would have the arm press the held object on into its support. From the crossing on, the
// first sample at which the fingers stop closing (the measure's local minimum) or the wrist stops
// approaching the object (its velocity along the approach, the wrist's way over the 0.3 s before
// the crossing, at a local minimum or no longer toward it) is the first one closed; never past
// the closed run. Base-frame metres and seconds: the same on any camera and frame rate.
void close_where_the_grip_is_made(std::span<const double> t, std::span<const double> measure,
                                  std::span<const Vec3> wrist, std::vector<bool>& closed);

// Runs of one state shorter than `dwell` seconds between two runs of the other take their
// neighbours' state, shortest first. Exposed for tests.
void drop_short_runs(std::span<const double> t, std::vector<bool>& closed, double dwell);

}  // namespace mimic
