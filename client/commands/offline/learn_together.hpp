#pragma once
// mimic learn A B ... -o skill.json: one skill from several demonstrations (docs/promp.md), each
// read and prepared as `mimic learn` prepares one (learn/features/learn_from.hpp): a trajectory as
// given, a hand track with its mean filter and orientation feature. The skill written is the
// distribution's mean, an ordinary skill document; the quality report goes to --report.
#include <string>
#include <vector>

#include "core/json/json_codec.hpp"
#include "core/learn_params.hpp"
#include "core/skill.hpp"

namespace mimic::cli {

struct Together {
  Skill skill;
  Json report;  // {"quality": ..., "grasp": ..., "inputs": [...]}
};

Together learn_together(const std::vector<std::string>& files, const LearnParams& params, bool exclude_outliers);

}  // namespace mimic::cli
