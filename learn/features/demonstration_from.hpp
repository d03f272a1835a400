#pragma once
// From sources to a learnable Demonstration: hand tracks (gaps filled, smoothed with the mean
// filter, grasp re-thresholded with the skill's params) and plain trajectories (smoothed).
#include "core/demonstration.hpp"
#include "core/hand_track.hpp"
#include "core/learn_params.hpp"
#include "learn/features/track/gap_filling.hpp"

namespace mimic {

// A track that is still raw (filter_window 1) is smoothed with params.track_filter_window() at
// its frame period; a track that extraction already smoothed is not filtered twice. An orientation_feature set in the
// params must be the track's. The grasp flag is recomputed from the track's grasp measure with
// the params' grasp schedule (threshold or auto, dwell): a grasp_measure set in the params must
// be one the track carries (a closure track carries the thumb-index distance in the metric hand,
// which a fixed grasp_threshold in metres reads), else InputError.
Demonstration demonstration_from_track(HandTrack track, const LearnParams& params,
                                       GapReport* gaps = nullptr);
// The same track as a HandTrack (gaps filled, grasp re-thresholded, smoothed), for plots beside
// what was learned from it.
HandTrack track_as_learned(HandTrack track, const LearnParams& params, GapReport* gaps = nullptr);

// Mean filter on positions and, in the tangent space of each sample, orientations; grip as is.
Demonstration smooth_demonstration(const Demonstration& demo, int k);

}  // namespace mimic
