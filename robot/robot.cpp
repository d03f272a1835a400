#include "robot/robot.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json/json_reader.hpp"

namespace mimic::robot {
namespace {

using namespace mimic::json_detail;

JointVector joint_numbers(const Json& j, const std::string& path) {
  const Json& a = array(j, path, kArmDof);
  JointVector v;
  for (int i = 0; i < kArmDof; ++i) {
    v[i] = number(a[static_cast<std::size_t>(i)], index(path, static_cast<std::size_t>(i)));
    if (!(v[i] > 0)) throw InputError(index(path, static_cast<std::size_t>(i)), "must be positive");
  }
  return v;
}

CartesianLimits cartesian(const Json& j, const std::string& path) {
  CartesianLimits c;
  double* fields[] = {&c.velocity, &c.acceleration, &c.jerk};
  const char* names[] = {"velocity", "acceleration", "jerk"};
  for (int i = 0; i < 3; ++i) {
    *fields[i] = number(member(j, names[i], path), join(path, names[i]));
    if (!(*fields[i] > 0)) throw InputError(join(path, names[i]), "must be positive");
  }
  return c;
}

}  // namespace

Robot Robot::load(const std::string& urdf_xml, const std::string& limits_json) {
  Json j;
  try {
    j = Json::parse(limits_json);
  } catch (const Json::parse_error& e) {
    throw InputError("limits", std::string("is not JSON: ") + e.what());
  }
  check_header(j, "robot_limits", 1);
  Robot r;
  r.name = string(member(j, "robot", ""), "robot");
  r.description = parse_urdf(urdf_xml);
  r.model = ArmModel::from_description(r.description, string(member(j, "base_link", ""), "base_link"),
                                       string(member(j, "tool_link", ""), "tool_link"));
  RobotLimits& l = r.limits;
  // What the URDF says of each joint of the chain.
  l.lower = r.model.lower;
  l.upper = r.model.upper;
  l.velocity = r.model.max_velocity;
  l.torque = r.model.max_effort;
  // What it cannot say, for the same joints by name, in the chain's order.
  const Json& joints = member(j, "joints", "");
  const Json& names = array(member(joints, "names", "joints"), "joints.names", kArmDof);
  for (int i = 0; i < kArmDof; ++i) {
    const std::string& chain = r.description.joints[static_cast<std::size_t>(r.model.joint_index[i])].name;
    l.joint_names[i] = string(names[static_cast<std::size_t>(i)], index("joints.names", static_cast<std::size_t>(i)));
    if (l.joint_names[i] != chain)
      throw InputError(index("joints.names", static_cast<std::size_t>(i)),
                       "must be " + chain + " (the URDF's joint " + std::to_string(i + 1) + " from base to tool)");
  }
  l.acceleration = joint_numbers(member(joints, "acceleration", "joints"), "joints.acceleration");
  l.jerk = joint_numbers(member(joints, "jerk", "joints"), "joints.jerk");
  l.torque_rate = joint_numbers(member(joints, "torque_rate", "joints"), "joints.torque_rate");
  const Json& c = member(j, "cartesian", "");
  l.translation = cartesian(member(c, "translation", "cartesian"), "cartesian.translation");
  l.rotation = cartesian(member(c, "rotation", "cartesian"), "cartesian.rotation");
  l.control_period = number(member(j, "control_period", ""), "control_period");
  if (!(l.control_period > 0 && l.control_period <= 0.1)) throw InputError("control_period", "must be in (0, 0.1] s");
  const Json& p = member(j, "planning", "");
  l.joint_position_margin = number(member(p, "joint_position_margin", "planning"), "planning.joint_position_margin");
  if (!(l.joint_position_margin >= 0 && 2 * l.joint_position_margin < (l.upper - l.lower).minCoeff()))
    throw InputError("planning.joint_position_margin", "must be at least 0 and leave every joint a range");
  l.limit_fraction = number(member(p, "limit_fraction", "planning"), "planning.limit_fraction");
  if (!(l.limit_fraction > 0.5 && l.limit_fraction <= 1)) throw InputError("planning.limit_fraction", "must be in (0.5, 1]");
  return r;
}

const Robot& Robot::panda() {
  static const Robot r = load(panda_urdf(), panda_limits_json());
  return r;
}

}  // namespace mimic::robot
