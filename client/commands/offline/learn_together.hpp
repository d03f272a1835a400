#pragma once
// mimic learn A B ... -o skill.json: one skill from several demonstrations (docs/promp.md), each
// read and prepared as `mimic learn` prepares one (learn/features/learn_from.hpp): a trajectory as
// given, a hand track with its mean filter and orientation feature. The skill written is the
// distribution's mean, an ordinary skill document; the quality report goes to --report.
#include <string>
#include <variant>
#include <vector>

#include "core/json/json_codec.hpp"
#include "core/demonstration.hpp"
#include "core/hand_track.hpp"
#include "core/learn_params.hpp"
#include "core/skill.hpp"

namespace mimic::cli {

// An input of `mimic learn`: a hand track (.json) or a trajectory (CSV); a file that is neither is an
// InputError naming it.
using LearningInput = std::variant<HandTrack, Demonstration>;
LearningInput read_learning_input(const std::string& path);

struct Together {
  Skill skill;
  Json report;  // {"quality": ..., "grasp": ..., "inputs": [...]}
};

Together learn_together(const std::vector<std::string>& files, const LearnParams& params, bool exclude_outliers);

}  // namespace mimic::cli
