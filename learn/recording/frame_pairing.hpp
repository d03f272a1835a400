#pragma once
// Pairing colour frames with depth frames by time, shared by every reader (docs/recordings.md):
// each colour frame takes the nearest depth frame when it lies within half a frame period of the
// slower stream (a 6 fps camera's frames are 167 ms apart; 20 ms would refuse them all). The
// period comes from the streams' declared rates, else from the median spacing of the stamps.
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace mimic::recording {

// Median spacing of increasing stamps (seconds); nullopt with fewer than two.
std::optional<double> median_period(std::span<const double> stamps);

// Half the longer of the two periods; 20 ms when neither is known.
double pairing_tolerance(std::optional<double> color_period, std::optional<double> depth_period);

// For each colour stamp, the index of the nearest depth stamp (both increasing) and its gap.
struct Pairing {
  std::vector<std::optional<std::size_t>> depth_of;  // nullopt: none within the tolerance
  std::size_t paired = 0;
  double nearest_gap = -1;  // seconds: the smallest gap found, paired or not (-1: no frames)
};
Pairing pair_frames(std::span<const double> color, std::span<const double> depth, double tolerance);

// "no colour frame has a depth frame within 83 ms (12 colour, 12 depth frames; the nearest pair
// is 102 ms apart)": what was found, for the error a user sees.
std::string no_pairs_message(std::size_t color_frames, std::size_t depth_frames, double tolerance, double nearest_gap);

}  // namespace mimic::recording
