#pragma once
// Learning a skill from what a user gives, the one path behind `mimic learn` and the server:
//   a trajectory (CSV, demonstration JSON) is learned as given unless filter_window is set;
//   a hand track gets the paper's mean filter (k = 10) unless it was smoothed at extraction (then
//   another explicit window is refused), and its own orientation feature.
// The skill's params record what was used (filter window, orientation feature), and its quality
// is measured against the input as given, and against the smoothed demo when learning smoothed it.
#include "core/demonstration.hpp"
#include "core/hand_track.hpp"
#include "core/skill.hpp"

namespace mimic {

Skill learn_from_trajectory(const Demonstration& given, const LearnParams& params);
Skill learn_from_track(const HandTrack& track, const LearnParams& params);

}  // namespace mimic
