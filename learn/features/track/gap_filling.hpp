#pragma once
// Gaps: frames with no hand or no depth. Short interior gaps are filled (positions linearly; the
// orientation as the track's feature holds it: a paper track's angles linearly, a palm track's
// hand by slerp, the other read from it; the grasp flag held from before the gap); leading and
// trailing gaps are trimmed (the demonstration starts when the hand is first seen); a track
// whose longest gap is longer than `max_gap` seconds is refused with an InputError. Orientation
// gaps (observed frames whose hand turned faster than a hand can: orientation_interpolated) take
// the orientation of the kept frames around them the same way, whatever their length (their
// position was observed; track_plausibility.hpp keeps the longest consistent chain).
#include "core/hand_track.hpp"

namespace mimic {

struct GapReport {
  std::size_t gaps_filled = 0;
  std::size_t samples_filled = 0;
  std::size_t samples_trimmed = 0;
  double longest_gap = 0;  // seconds between the observations on either side
};

GapReport fill_gaps(HandTrack& track, double max_gap);

}  // namespace mimic
