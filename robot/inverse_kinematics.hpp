#pragma once
// Damped-least-squares inverse kinematics on the arm model, within the joint limits: where the
// simulated robot starts so that its TCP is at a trajectory's first pose.
#include <optional>
#include <vector>

#include "robot/arm_model.hpp"

namespace mimic::robot {

struct IkSolution {
  JointVector q;
  double position_error = 0;     // m
  double orientation_error = 0;  // rad
  double limit_margin = 0;       // smallest distance to a joint limit, rad
};

// From one seed; nullopt when it does not converge to 0.1 mm / 0.05 deg.
std::optional<IkSolution> solve_ik(const ArmModel& m, const Eigen::Isometry3d& target, const JointVector& seed);
// From the given seeds and a fixed set of spread ones: the converged solution farthest from the
// joint limits, or nullopt when the pose is out of reach.
std::optional<IkSolution> solve_ik_best(const ArmModel& m, const Eigen::Isometry3d& target,
                                        const std::vector<JointVector>& seeds = {});

double joint_limit_margin(const ArmModel& m, const JointVector& q);

// `count` seeds spread over the joint ranges (the middle 80 % of each), the same every run.
std::vector<JointVector> spread_seeds(const ArmModel& m, int count);

}  // namespace mimic::robot
