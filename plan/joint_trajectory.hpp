#pragma once
// space=joint: a planned Cartesian trajectory as the joint positions, velocities and
// accelerations of the arm following it (robot/path_ik.hpp, every sample), in the shape of a ROS
// trajectory_msgs/JointTrajectory: joint_names, and points of positions, velocities,
// accelerations and time_from_start {sec, nanosec} (from the first sample), for controllers that
// take joint trajectories (docs/api.md#joint-space).
#include <array>
#include <string>
#include <vector>

#include "core/csv/trajectory_writer.hpp"
#include "plan/limited_rollout.hpp"

namespace mimic::plan {

struct JointTrajectory {
  std::array<std::string, robot::kArmDof> joint_names;
  std::vector<double> t;  // s, the Cartesian samples' times
  std::vector<robot::JointVector> positions, velocities, accelerations;
  std::vector<double> gripper;  // 1 closed, 0 open
  bool reached_goal = false;
  double goal_distance = 0;
};

// Throws robot::LimitError (unreachable, naming the first unreachable time) when the arm cannot
// follow the path.
JointTrajectory joint_trajectory(const robot::Robot& robot, const PlannedTrajectory& planned);

// The document, `members` (plan/limits_json.hpp's) appended before its end.
void write_joint_trajectory_json(const JointTrajectory& j, const std::string& members, std::string& out, NumberFormat f);
// t, q1..q7, qd1..qd7, qdd1..qdd7, gripper.
void write_joint_trajectory_csv(const JointTrajectory& j, std::string& out, NumberFormat f);

}  // namespace mimic::plan
