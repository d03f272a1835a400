#pragma once
// The grasp signal of a demonstration (docs/grasp.md): the thumb-index distance over time ->
// closed/open. A fixed threshold (the paper's 0.10 m, optional hysteresis), or by default one that
// adapts to the demonstration: a split between its open and closed distances (two classes of
// the observed distances, Otsu's criterion), bounded, with hysteresis above it. Then a close or
// release held for less than `dwell` seconds is ignored (a blurred frame, a finger hidden by the
// object); a state at either end of the recording is kept, since the recording cuts it short.
#include <optional>
#include <span>
#include <vector>

#include "core/hand_track.hpp"
#include "core/learn_params.hpp"

namespace mimic {

struct GraspOptions {
  std::optional<double> threshold;  // metres; unset: auto
  std::optional<double> release;    // with a fixed threshold: reopen above this
  double dwell = 0.3;               // seconds
  static GraspOptions from(const LearnParams& p) { return {p.grasp_threshold, p.grasp_release_threshold, p.grasp_dwell}; }
};

// Bounds of the automatic threshold: a closed hand's thumb and index tips are at least 1.5 cm
// apart around an object; an open hand's at most 12 cm.
inline constexpr double kAutoThresholdMin = 0.015, kAutoThresholdMax = 0.12;
// Two classes whose means are closer than this are one: the hand never changed its grip.
inline constexpr double kAutoMinSeparation = 0.025;
// A demonstration with one grip throughout is closed when its median distance is below this.
inline constexpr double kAutoConstantSplit = 0.05;
// The grasp closes once the distance has fallen this fraction of the way from the open class's
// mean toward the closed one's (docs/grasp.md: 0.5 closes synthesized pinches 2 frames late;
// 0.2-0.4 meet both the real and the synthesized recordings' transitions).
inline constexpr double kAutoCloseFraction = 0.35;

struct GraspSchedule {
  std::vector<bool> closed;
  double close_below = 0, open_above = 0;  // the thresholds used
  bool automatic = false;
};

// `observed[i]` marks the samples whose distance was measured (the others, interpolated across
// gaps, follow the hysteresis but do not decide the automatic threshold).
GraspSchedule grasp_schedule(std::span<const double> t, std::span<const double> distance,
                             std::span<const bool> observed, const GraspOptions& options);

// The schedule of a (gap-filled) track's thumb_index: sets every sample's grasp flag and the
// track's thresholds. Used by extraction, and again when a skill is learned with other params.
GraspSchedule apply_grasp_schedule(HandTrack& track, const GraspOptions& options);

// Runs of one state shorter than `dwell` seconds between two runs of the other take their
// neighbours' state, shortest first. Exposed for tests.
void drop_short_runs(std::span<const double> t, std::vector<bool>& closed, double dwell);

}  // namespace mimic
