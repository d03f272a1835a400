#pragma once
// A demonstration prepared as learn_from_track / learn_from_trajectory prepare one before the fit
// (learn/features/learn_from.hpp): a hand track with its mean filter and its orientation feature, a
// trajectory as given unless filter_window is set; with the params that records. For learning one
// skill from several (learn/promp/promp.hpp, docs/promp.md), by `mimic learn A B ...` and the server.
#include <string_view>

#include "core/demonstration.hpp"
#include "core/hand_track.hpp"
#include "core/json/json_codec.hpp"
#include "core/learn_params.hpp"

namespace mimic {

struct PreparedDemonstration {
  Demonstration demo;
  LearnParams used;  // filter_window and orientation_feature as applied
};

// Throws InputError as learn_from_track does (an explicit filter window on a track smoothed at extraction).
PreparedDemonstration prepare_track(const HandTrack& track, const LearnParams& params);
PreparedDemonstration prepare_trajectory(const Demonstration& given, const LearnParams& params);

// A demo as the store keeps it (its content kind, "hand_track" or a trajectory, and its JSON),
// prepared as above: what learning a version from stored demos and aligning them for the web both read.
PreparedDemonstration prepare_content(std::string_view kind, const Json& content, const LearnParams& params);

}  // namespace mimic
