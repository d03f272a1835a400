#include "plan/joint_trajectory.hpp"

#include <cmath>
#include <cstdint>

#include "robot/path_ik.hpp"
#include "robot/tool_frame.hpp"

namespace mimic::plan {

JointTrajectory joint_trajectory(const robot::Robot& robot, const PlannedTrajectory& planned) {
  const Trajectory& t = planned.limited.trajectory;
  JointTrajectory out;
  out.joint_names = robot.limits.joint_names;
  out.reached_goal = t.reached_goal;
  out.goal_distance = t.goal_distance;
  if (t.samples.empty()) return out;
  robot::JointVector start = planned.limited.start_q;
  if (!planned.limits_applied) {  // no limit check ran: the arm's start is found here
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.translation() = t.samples.front().position;
    x.linear() = robot::tcp_from_gripper(t.samples.front().orientation).toRotationMatrix();
    const auto s = robot::start_configuration(robot, x);
    if (!s)
      throw robot::LimitError(robot::LimitError::Kind::unreachable, "start", "the first pose is out of the robot's reach",
                              std::nullopt, t.samples.front().t);
    start = s->q;
  }
  robot::JointPath path = robot::joint_path(robot, t, start, 1);
  if (path.unreachable_at) {
    char at[32];
    std::snprintf(at, sizeof at, "%.3f s", *path.unreachable_at);
    throw robot::LimitError(robot::LimitError::Kind::unreachable, "goal",
                            "the path is out of the robot's reach at t = " + std::string(at) + ": " + path.unreachable_reason,
                            std::nullopt, *path.unreachable_at);
  }
  robot::joint_rates(path, out.velocities, out.accelerations);
  out.t = std::move(path.t);
  out.positions = std::move(path.q);
  out.gripper.reserve(t.samples.size());
  for (const TrajectorySample& s : t.samples) out.gripper.push_back(s.gripper);
  return out;
}

namespace {

void vector7(std::string& out, const robot::JointVector& v, NumberFormat f) {
  out += '[';
  for (int i = 0; i < robot::kArmDof; ++i) {
    if (i) out += ',';
    append_number(out, v[i], f);
  }
  out += ']';
}

}  // namespace

void write_joint_trajectory_json(const JointTrajectory& j, const std::string& members, std::string& out, NumberFormat f) {
  out.clear();
  out.reserve(256 + j.t.size() * 420);
  out += "{\"kind\":\"joint_trajectory\",\"schema_version\":1,\"joint_names\":[";
  for (int i = 0; i < robot::kArmDof; ++i) {
    if (i) out += ',';
    out += '"';
    out += j.joint_names[static_cast<std::size_t>(i)];
    out += '"';
  }
  out += "],\"points\":[";
  const double t0 = j.t.empty() ? 0 : j.t.front();
  for (std::size_t k = 0; k < j.t.size(); ++k) {
    if (k) out += ',';
    out += "{\"positions\":";
    vector7(out, j.positions[k], f);
    out += ",\"velocities\":";
    vector7(out, j.velocities[k], f);
    out += ",\"accelerations\":";
    vector7(out, j.accelerations[k], f);
    const auto ns = static_cast<std::int64_t>(std::llround((j.t[k] - t0) * 1e9));
    out += ",\"time_from_start\":{\"sec\":";
    out += std::to_string(ns / 1000000000);
    out += ",\"nanosec\":";
    out += std::to_string(ns % 1000000000);
    out += "}}";
  }
  out += "],\"gripper\":[";
  for (std::size_t k = 0; k < j.gripper.size(); ++k) {
    if (k) out += ',';
    append_number(out, j.gripper[k], f);
  }
  out += "],\"reached_goal\":";
  out += j.reached_goal ? "true" : "false";
  out += ",\"goal_distance\":";
  append_number(out, j.goal_distance, NumberFormat::full());
  out += members;
  out += "}\n";
}

void write_joint_trajectory_csv(const JointTrajectory& j, std::string& out, NumberFormat f) {
  out.clear();
  out.push_back('t');
  for (const char* prefix : {"q", "qd", "qdd"})
    for (int i = 1; i <= robot::kArmDof; ++i) {
      out += ',';
      out += prefix;
      out += std::to_string(i);
    }
  out += ",gripper\n";
  for (std::size_t k = 0; k < j.t.size(); ++k) {
    append_number(out, j.t[k], f);
    for (const auto* column : {&j.positions, &j.velocities, &j.accelerations})
      for (int i = 0; i < robot::kArmDof; ++i) {
        out += ',';
        append_number(out, (*column)[k][i], f);
      }
    out += ',';
    append_number(out, j.gripper[k], f);
    out += '\n';
  }
}

}  // namespace mimic::plan
