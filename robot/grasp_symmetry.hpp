#pragma once
// A parallel-jaw gripper's symmetry: the same grasp turned by pi about its approach axis (the
// TCP's z) closes the same two fingers on the same two faces (docs/robot.md, "The gripper's
// symmetry"). Where the demonstrated orientation leaves a joint's range (a hand turned past
// joint 7's reach), the turned one may fit: its wrist is pi away. One choice for a whole
// trajectory, never a flip mid-way, made by construction: the demonstrated orientation while its
// joint path keeps the planning's margin inside every range with no more than kSearchPostureAbove
// of slowing (a path near a singularity needs more; the turned wrist may pass it far away); else
// the one whose path reaches further, then keeps the margin, then needs the least slowing, then
// keeps the larger margin. What is served is then the turned orientation, so the
// served trajectory is what the robot does.
#include <optional>

#include "core/trajectory.hpp"
#include "robot/path_ik.hpp"

namespace mimic::robot {

// The served gripper orientation whose TCP is `gripper`'s turned by pi about its z.
Eigen::Quaterniond turned_about_approach(const Eigen::Quaterniond& gripper);
// Every sample's orientation turned so. Positions and angular rates are unchanged: a constant
// turn in the tool's own frame (R -> R Rz(pi)) leaves the base-frame angular velocity as it is.
void turn_about_approach(Trajectory& trajectory);

struct SymmetricStart {
  PathStart start;       // of the trajectory as chosen
  bool turned = false;   // the chosen one is the trajectory turned about the approach
};
// path_start (robot/path_ik.hpp) for `trajectory` as it is and, when that path leaves the ranges
// by `margin` or needs more than kSearchPostureAbove of slowing, for it turned; the choice above.
// nullopt: neither's first pose is in reach.
std::optional<SymmetricStart> symmetric_path_start(const Robot& robot, const Trajectory& trajectory, std::size_t stride,
                                                   double margin);

}  // namespace mimic::robot
