#pragma once
// One line for a person about a trajectory's limits (the members of plan/limits_json.hpp, as a
// reply or an offline rollout gives them): the robot, within or not, the time scaling, and the
// limit nearest to its peak.
#include <nlohmann/json.hpp>
#include <string>

namespace mimic::cli {

std::string limits_summary(const nlohmann::json& document);

}  // namespace mimic::cli
