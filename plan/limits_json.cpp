#include "plan/limits_json.hpp"

#include <cmath>
#include <cstdio>

namespace mimic::plan {
namespace {

void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  out.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "%.6g", v)));
}

}  // namespace

void append_limits_members(std::string& out, const robot::Robot& robot, const PlannedTrajectory& planned) {
  using robot::Limit;
  if (!planned.limits_applied) {
    out += ",\"limits\":\"none\"";
    return;
  }
  const robot::LimitedTrajectory& l = planned.limited;
  out += ",\"limits\":\"";
  out += robot.name;
  out += "\",\"time_scaling\":{\"factor\":";
  number(out, l.scale.factor);
  out += ",\"binding_limit\":";
  if (l.scale.binding) {
    out += '"';
    out += robot::limit_name(*l.scale.binding);
    out += '"';
  } else {
    out += "null";
  }
  out += ",\"requested_duration\":";
  number(out, planned.requested_duration);
  out += ",\"duration\":";
  number(out, planned.requested_duration * l.scale.factor);
  out += ",\"eased_start\":";
  number(out, l.eased.start);
  out += ",\"eased_end\":";
  number(out, l.eased.end);
  const robot::Feasibility& f = l.feasibility;
  out += "},\"feasibility\":{\"within_limits\":";
  out += f.within_limits() ? "true" : "false";
  out += ",\"joints_checked\":";
  out += f.joints_checked ? "true" : "false";
  if (f.joints_checked) {
    out += ",\"start_q\":[";
    for (int i = 0; i < robot::kArmDof; ++i) {
      if (i) out += ',';
      number(out, l.start_q[i]);
    }
    out += "],\"turned_about_approach\":";
    out += l.turned_about_approach ? "true" : "false";
  }
  out += ",\"peaks\":{";
  bool first = true;
  for (int i = 0; i < robot::kLimitCount; ++i) {
    const auto limit = static_cast<Limit>(i);
    if (robot::is_joint_limit(limit) && !f.joints_checked) continue;
    const robot::LimitPeak& p = f[limit];
    if (!first) out += ',';
    first = false;
    out += '"';
    out += robot::limit_name(limit);
    out += "\":{\"peak\":";
    number(out, p.peak);
    out += ",\"limit\":";
    number(out, p.limit);
    out += ",\"margin\":";
    number(out, p.margin);
    if (limit == Limit::joint_position) {
      out += ",\"required_margin\":";
      number(out, f.joint_position_margin);
    }
    out += ",\"unit\":\"";
    out += robot::limit_unit(limit);
    out += "\",\"t\":";
    number(out, p.t);
    out += ",\"within\":";
    out += f.within(limit) ? "true" : "false";
    if (p.joint >= 0) {
      out += ",\"joint\":\"";
      out += robot.limits.joint_names[static_cast<std::size_t>(p.joint)];
      out += '"';
    }
    out += '}';
  }
  out += "}}";
}

nlohmann::json limits_json(const robot::Robot& robot, const PlannedTrajectory& planned) {
  std::string members;
  append_limits_members(members, robot, planned);
  members[0] = '{';  // the leading comma
  members += '}';
  return nlohmann::json::parse(members);
}

nlohmann::json robot_json(const robot::Robot& robot) {
  const robot::RobotLimits& l = robot.limits;
  const auto joints = [](const robot::JointVector& v) { return std::vector<double>(v.data(), v.data() + robot::kArmDof); };
  const auto cartesian = [](const robot::CartesianLimits& c) {
    return nlohmann::json{{"velocity", c.velocity}, {"acceleration", c.acceleration}, {"jerk", c.jerk}};
  };
  return {{"kind", "robot"},
          {"schema_version", 1},
          {"name", robot.name},
          {"joint_names", l.joint_names},
          {"joints",
           {{"lower", joints(l.lower)},
            {"upper", joints(l.upper)},
            {"velocity", joints(l.velocity)},
            {"acceleration", joints(l.acceleration)},
            {"jerk", joints(l.jerk)},
            {"torque", joints(l.torque)},
            {"torque_rate", joints(l.torque_rate)}}},
          {"cartesian", {{"translation", cartesian(l.translation)}, {"rotation", cartesian(l.rotation)}}},
          {"control_period", l.control_period},
          {"planning", {{"joint_position_margin", l.joint_position_margin}, {"limit_fraction", l.limit_fraction}}}};
}

}  // namespace mimic::plan
