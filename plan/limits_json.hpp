#pragma once
// How a reply shows a trajectory's limits: the members
//   "limits": "panda" | "none",
//   "time_scaling": {"factor", "binding_limit", "requested_duration", "duration", "eased_start",
//                    "eased_end"},
//   "feasibility": {"within_limits", "joints_checked", "start_q", "peaks": {<limit>: {"peak",
//                   "limit", "margin", "unit", "t"[, "joint"]}, ...}}
// (schema/trajectory.schema.json), written straight into a string for the server's hot path.
#include <nlohmann/json.hpp>
#include <string>

#include "plan/limited_rollout.hpp"

namespace mimic::plan {

// Appends the members above, each preceded by a comma (to follow a document's other members).
void append_limits_members(std::string& out, const robot::Robot& robot, const PlannedTrajectory& planned);

// The same as a JSON object of those members.
nlohmann::json limits_json(const robot::Robot& robot, const PlannedTrajectory& planned);

// The robot and every limit it is held to (GET /v1/robot, schema/robot.schema.json).
nlohmann::json robot_json(const robot::Robot& robot);

}  // namespace mimic::plan
