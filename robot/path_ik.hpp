#pragma once
// Inverse kinematics along a Cartesian path: the joint path a Cartesian impedance controller
// takes when it follows the path, checked for reach.
//
// The controller of sim/ (and of Franka's examples) holds its start posture in the nullspace with
// a weak spring: along the path the arm's self-motion drifts back toward that posture. Each sample
// is solved by Newton steps from the one before (q += J+ e, the first step also pulling the
// nullspace a little toward q_start: a first-order pull with the spring's time constant, 0.25 s):
// the path stays on the branch it starts on, and a sample
// it cannot reach within a few steps (out of reach, or through a singularity where the branch
// would have to flip) is the first unreachable time. Joint limits are not enforced here: the
// controller does not enforce them either; the limit check reports how close the path comes.
#include <optional>
#include <string>
#include <vector>

#include "core/trajectory.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/robot.hpp"

namespace mimic::robot {

// Where the arm starts for a tool pose: Newton from the ready pose toward the middle of every
// joint's range; the spread seeds of solve_ik_best when that does not converge. Deterministic,
// so the simulator starts where the limit check assumed.
std::optional<IkSolution> start_configuration(const Robot& robot, const Eigen::Isometry3d& tool);

struct JointPath {
  std::vector<double> t;          // s, of the samples solved (every `stride`-th, and the last)
  std::vector<JointVector> q;     // rad
  std::vector<double> manipulability;  // sqrt(det(J J^T)) at each
  // The first sample the path cannot reach (the arrays stop before it), and why.
  std::optional<double> unreachable_at;
  std::string unreachable_reason;
};

// The joint path of `trajectory` (its gripper-frame poses; the TCP by robot/tool_frame.hpp) from
// `start` (the configuration at its first sample), solving every `stride`-th sample.
JointPath joint_path(const Robot& robot, const Trajectory& trajectory, const JointVector& start, std::size_t stride = 1);

// Where the arm starts for a whole path, and the path from there. The redundancy leaves several
// start configurations for the first pose (elbow, wrist), and a path with large turns of the
// tool can keep inside the joint ranges from one and not from another, or pass a singularity
// from one and not from another: the start configuration's candidates (start_configuration's
// first, then Newton from a fixed set of seeds toward the middle of the ranges) are tried in turn
// until a path stays `margin` inside every joint's range and needs no more than
// kSearchPostureAbove of slowing. When the first start's path keeps the margin but is slower
// than that, every candidate is tried, the seeds' own postures too (other elbows and wrists),
// and the least slowing wins (docs/robot.md, "Away from singularities"): so the slower rollouts
// of time scaling, and the simulator, which choose again on what is served, choose alike.
// Otherwise the one that reaches furthest, then keeps the margin, then keeps the larger margin.
// Deterministic: the simulator starts where the limit check did. nullopt: the first pose is out
// of reach.
struct PathStart {
  IkSolution start;
  JointPath path;
  double margin = 0;  // rad: the path's least distance to a joint limit (reachable part)
  // The least uniform slowing that brings the path's joint velocities and accelerations (on its
  // grid) within their limits. Near a singularity of the arm (the wrist's joints 5 and 7 in line,
  // joint 6 near 0 or pi) the self-motion races; another start posture passes the same tool path
  // clear of it.
  double rate_factor = 1;
};
// A path whose joints need more slowing than this is worth a search for a better posture: the
// other start candidates are tried, and the least slowing wins. (A cost, not a limit: any factor
// is served if time scaling cures it.)
inline constexpr double kSearchPostureAbove = 4;
// The stride that solves the path about every `spacing` seconds (1: every sample).
std::size_t check_stride(const Trajectory& trajectory, double spacing);
std::optional<PathStart> path_start(const Robot& robot, const Trajectory& trajectory, std::size_t stride, double margin);

// Joint velocities and accelerations of a path by finite differences on its (even) time grid:
// second order inside and at the ends.
void joint_rates(const JointPath& path, std::vector<JointVector>& qd, std::vector<JointVector>& qdd);

}  // namespace mimic::robot
