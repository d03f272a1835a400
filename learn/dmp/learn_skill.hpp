#pragma once
// learn_skill: fit a skill and measure how well it reproduces its own demonstration (the quality
// stored with every skill version).
#include "core/demonstration.hpp"
#include "core/skill.hpp"

namespace mimic {

// The demonstration is used as given (smooth it first: learn/features/demonstration_from.hpp).
Skill learn_skill(const Demonstration& demo, const LearnParams& params);

// Reproduction error of a skill on a demonstration: rollout at 1 ms from the demo's start to its
// goal, compared at the demo's sample times.
SkillQuality measure_reproduction(const Skill& skill, const Demonstration& demo);

}  // namespace mimic
