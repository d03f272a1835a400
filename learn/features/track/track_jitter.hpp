#pragma once
// How steady a track is (the quality report and the paper's Fig. 4, docs/hand-3d.md): the wrist's
// jitter and the hand's rotation from frame to frame, each over the frames observed.
#include <vector>

#include "core/hand_track.hpp"

namespace mimic {

// RMS second difference of the wrist (mm) over triples of consecutive samples observed in `raw`
// (the same triples before and after filtering, so the two figures compare).
double wrist_jitter_mm(const HandTrack& track, const HandTrack& raw);

// Per sample, the hand's rotation (degrees) from the sample before, where both were observed
// (valid); NaN elsewhere (the first sample, and next to a gap or an interpolated sample).
std::vector<double> frame_turns_deg(const HandTrack& track);

struct TurnStats {
  double median = 0, max = 0;  // degrees, over the pairs frame_turns_deg measured; 0 with none
};
TurnStats turn_stats(const HandTrack& track);

}  // namespace mimic
