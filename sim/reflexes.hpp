#pragma once
// The simulator stops like the robot: libfranka-style reflexes that abort a run with the
// reflex's name (the name of the franka::Errors flag a Panda raises) and time, where a Panda
// would stop instead of clipping the command or running on (docs/simulator.md#reflexes):
//   joint_position_limits_violation      a measured joint beyond its position limit
//   joint_velocity_violation             a measured joint faster than its velocity limit
//   cartesian_velocity_violation         the measured tool faster than 1.7 m/s or 2.5 rad/s
//   cartesian_motion_generator_velocity_discontinuity
//                                        the commanded tool acceleration beyond 13 m/s^2 or 25 rad/s^2
//                                        (the commanded velocity changing faster than that)
//   tau_j_range_violation                a commanded (= applied) torque beyond the joint's limit
//   controller_torque_discontinuity      a commanded torque changing faster than 1000 Nm/s
// The limits are the robot's own (robot/robot_limits.hpp), at 100 %: the planning keeps its
// margin below them.
#include <optional>
#include <string>

#include "robot/robot.hpp"
#include "sim/impedance_controller.hpp"

namespace mimic::sim {

struct Reflex {
  std::string name;    // the libfranka error flag
  double t = 0;        // s, trajectory time (negative while settling)
  std::string detail;  // what tripped it: "panda_joint4 at 2.31 rad/s (limit 2.175 rad/s)"
};

class ReflexMonitor {
 public:
  explicit ReflexMonitor(const robot::Robot& robot, const JointVector& initial_torque);
  // One control tick: the measured state and tool twist, the commanded target and torque.
  std::optional<Reflex> check(double t, const JointVector& q, const JointVector& qd, const Vector6& twist,
                              const CartesianTarget& target, const JointVector& tau, double dt);

 private:
  const robot::Robot* robot_;
  JointVector last_tau_;
};

}  // namespace mimic::sim
