#include "plan/obstacle_plan.hpp"

#include <charconv>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/csv/trajectory_writer.hpp"

#include "core/error.hpp"

namespace mimic::plan {

bool obstacles_policy_best_effort(const std::optional<std::string>& policy) {
  if (!policy || *policy == "strict") return false;
  if (*policy == "best_effort") return true;
  throw InputError("obstacles_policy", "must be strict (the default: refuse a path that keeps no margin) or best_effort");
}

std::optional<Vec3> held_size_of(const std::string& text, const std::string& field) {
  if (text == "none") return std::nullopt;
  Vec3 v;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int a = 0; a < 3; ++a) {
    const auto [next, ec] = std::from_chars(p, end, v[a]);
    const bool last = a == 2;
    if (ec != std::errc() || (last ? next != end : (next == end || *next != ',')))
      throw InputError(field, "must be none or three sides sx,sy,sz in metres (the held object in the TCP frame)");
    p = last ? next : next + 1;
  }
  if (!v.allFinite() || v.minCoeff() <= 0 || v.maxCoeff() > 2)
    throw InputError(field, "each side must be in (0, 2] metres");
  return v;
}

const std::vector<double>& coupling_schedule() {
  static const std::vector<double> schedule = {0, 0.01, 0.03, 0.1, 0.3, 1.0};
  return schedule;
}

GripperShape gripper_shape_of(const ObstacleOptions& options, const robot::Robot* robot) {
  const robot::RobotDescription& description = robot ? robot->description : robot::panda_description();
  return robot::gripper_shape(description, options.held_size);
}

std::optional<ObstacleRefusal> obstacle_refusal(const AvoidanceOutcome& a, const ObstacleOptions& options) {
  if (a.clear || options.best_effort) return std::nullopt;
  std::size_t worst = 0;
  double worst_slack = 1e300;
  for (std::size_t i = 0; i < a.clearances.size(); ++i) {
    const double slack = a.clearances[i].distance - options.obstacles[i].margin;
    if (slack < worst_slack) worst_slack = slack, worst = i;
  }
  const avoidance::Clearance& c = a.clearances[worst];
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "no path found keeps the margin of %s: the gripper comes within %.4f m of it (margin %.4f m) at t = %.3f s; "
                "move the start or goal, lower the margin, or ask obstacles_policy=best_effort for the best path found",
                obstacle_label(options.obstacles, worst).c_str(), c.distance, options.obstacles[worst].margin, c.t);
  return ObstacleRefusal{"obstacles[" + std::to_string(worst) + "]", buf};
}

void append_obstacles_members(std::string& out, const AvoidanceOutcome& a, const ObstacleOptions& options) {
  const auto number = [&](double v) { append_number(out, v, NumberFormat::fixed(6)); };
  out += ",\"obstacles\":{\"policy\":\"";
  out += options.best_effort ? "best_effort" : "strict";
  out += "\",\"clear\":";
  out += a.clear ? "true" : "false";
  out += ",\"coupling_strength\":";
  number(a.lambda);
  out += ",\"clearances\":[";
  for (std::size_t i = 0; i < a.clearances.size(); ++i) {
    if (i) out += ',';
    out += "{\"obstacle\":";
    out += nlohmann::json(obstacle_label(options.obstacles, i)).dump();
    out += ",\"clearance\":";
    number(a.clearances[i].distance);
    out += ",\"margin\":";
    number(options.obstacles[i].margin);
    out += ",\"t\":";
    number(a.clearances[i].t);
    out += ",\"kept\":";
    out += a.clearances[i].kept ? "true" : "false";
    out += '}';
  }
  out += ']';
  if (!a.detours.empty()) {
    out += ",\"detours\":[";
    for (std::size_t i = 0; i < a.detours.size(); ++i) {
      if (i) out += ',';
      out += "{\"obstacle\":";
      out += nlohmann::json(obstacle_label(options.obstacles, a.detours[i].obstacle)).dump();
      out += ",\"offset\":[";
      for (int k = 0; k < 3; ++k) {
        if (k) out += ',';
        number(a.detours[i].offset[k]);
      }
      out += "]}";
    }
    out += ']';
  }
  out += '}';
}

}  // namespace mimic::plan
