#pragma once
// Physical plausibility of a raw hand track over time (docs/hand-3d.md): a frame whose hand is
// not hand-shaped (its fitted scale far from the demonstration's, or joints too far apart), or
// whose wrist would have to move faster than a hand can, becomes a gap with its reason; a frame
// whose hand would have to turn faster than a hand can keeps its position and loses its
// orientation (an orientation gap, filled by slerp like a position gap). Runs on the raw track,
// before gaps are filled and before the mean filter, so a jump is removed rather than smeared.
#include <cstddef>
#include <vector>

#include "core/hand_track.hpp"

namespace mimic {

struct PlausibilityOptions {
  double max_speed = 3.0;   // m/s of the wrist between kept frames
  double max_angular_speed = 10.0;  // rad/s of the hand between frames whose orientation is kept
  double max_gap = 0.5;     // s: kept frames further apart than this are not compared
  // A frame's fitted hand scale may differ from the demonstration's median by this fraction.
  double scale_tolerance = 0.25;
};

struct PlausibilityReport {
  std::size_t too_fast = 0;
  std::size_t not_hand_shaped = 0;
  std::size_t turned_too_fast = 0;  // frames kept whose orientation became a gap
};

// The speed checks keep the largest set of frames in which every kept frame is reachable from
// the previous kept one at max_speed (the wrist) or max_angular_speed (the hand's rotation, among
// the frames the first kept): a longest chain, so one wrong frame at the start does not condemn
// the right ones after it (ties: the nearest predecessor, the earliest end). A frame looks back
// kLookback x max(max_gap, 0.5 s): a burst of wrong frames longer than that splits the track, and
// only its longest part is kept.
inline constexpr double kLookback = 4;
PlausibilityReport reject_implausible(HandTrack& track, const PlausibilityOptions& options);

// The longest chain among the samples at `candidates` (indices into track.samples, increasing)
// in which each is reachable(a, b) from its predecessor; true for the members. Exposed for tests.
template <class Reachable>
std::vector<bool> longest_reachable_chain(const HandTrack& track, const std::vector<std::size_t>& candidates,
                                          double lookback, Reachable reachable);

// Distances a real hand's joints keep (metres): wrist to index or pinky knuckle, thumb to index tip.
inline constexpr double kKnuckleMin = 0.04, kKnuckleMax = 0.16, kThumbIndexMax = 0.25;
bool hand_shaped(const HandJoints& joints);

template <class Reachable>
std::vector<bool> longest_reachable_chain(const HandTrack& track, const std::vector<std::size_t>& idx, double lookback,
                                          Reachable reachable) {
  const std::size_t n = idx.size();
  std::vector<bool> keep(n, false);
  if (n == 0) return keep;
  std::vector<int> length(n, 1);
  std::vector<long> prev(n, -1);
  for (std::size_t b = 0; b < n; ++b) {
    const HandSample& sb = track.samples[idx[b]];
    for (std::size_t a = b; a-- > 0;) {
      const HandSample& sa = track.samples[idx[a]];
      // Far enough back to step over a burst of wrong frames longer than max_gap (the gap check
      // then reports the hand lost) without searching the whole track from every frame.
      if (sb.t - sa.t > lookback && a + 1 < b) break;
      if (!reachable(sa, sb)) continue;
      if (length[a] + 1 > length[b]) length[b] = length[a] + 1, prev[b] = static_cast<long>(a);
    }
  }
  std::size_t end = 0;
  for (std::size_t b = 1; b < n; ++b)
    if (length[b] > length[end]) end = b;
  for (long k = static_cast<long>(end); k >= 0; k = prev[static_cast<std::size_t>(k)]) keep[static_cast<std::size_t>(k)] = true;
  return keep;
}

}  // namespace mimic
