#pragma once
// Physical plausibility of a raw hand track over time (docs/hand-3d.md): a frame whose hand is
// not hand-shaped (its fitted scale far from the demonstration's, or joints too far apart), or
// whose wrist would have to move faster than a hand can, becomes a gap with its reason. Runs on
// the raw track, before gaps are filled and before the mean filter, so a jump is removed rather
// than smeared.
#include <cstddef>

#include "core/hand_track.hpp"

namespace mimic {

struct PlausibilityOptions {
  double max_speed = 3.0;   // m/s of the wrist between kept frames
  double max_gap = 0.5;     // s: kept frames further apart than this are not compared
  // A frame's fitted hand scale may differ from the demonstration's median by this fraction.
  double scale_tolerance = 0.25;
};

struct PlausibilityReport {
  std::size_t too_fast = 0;
  std::size_t not_hand_shaped = 0;
};

// The speed check keeps the largest set of frames in which every kept frame is reachable from
// the previous kept one at max_speed (a longest chain, so one wrong frame at the start does not
// condemn the right ones after it; ties: the nearest predecessor, the earliest end). A frame
// looks back kLookback x max(max_gap, 0.5 s): a burst of wrong frames longer than that splits the
// track, and only its longest part is kept.
inline constexpr double kLookback = 4;
PlausibilityReport reject_implausible(HandTrack& track, const PlausibilityOptions& options);

// Distances a real hand's joints keep (metres): wrist to index or pinky knuckle, thumb to index tip.
inline constexpr double kKnuckleMin = 0.04, kKnuckleMax = 0.16, kThumbIndexMax = 0.25;
bool hand_shaped(const HandJoints& joints);

}  // namespace mimic
