#pragma once
// A hand track as the paper's Fig. 4 draws it: the hand's yaw, pitch and roll over time, raw
// against mean-filtered, its rotation from frame to frame (the orientation's jitter, with its
// median and largest before and after the filter), plus the grasp measure (the hand's opening, or the thumb-index distance)
// with the grasp thresholds and the grasp flag (its Fig. 5(e)). `mimic track --plot` writes it.
#include <string>

#include "core/hand_track.hpp"

namespace mimic {

// `raw`: the track before the mean filter; `filtered`: after it (the same samples).
std::string track_plot_svg(const HandTrack& raw, const HandTrack& filtered, const std::string& title);

}  // namespace mimic
