#pragma once
// Executing a trajectory on the simulated Panda: start where the trajectory starts (inverse
// kinematics), settle, follow it at 1 kHz under impedance control with the gripper on its
// channel, hold the end, and report how well it tracked and whether the task succeeded.
// The Skill/rollout split of the rest of Mimic holds here too: a Trajectory and a Scene are
// immutable inputs; the run owns its simulator and controller.
#include <limits>
#include <optional>
#include <vector>

#include "core/trajectory.hpp"
#include "sim/impedance_controller.hpp"
#include "sim/panda_sim.hpp"
#include "sim/reflexes.hpp"
#include "sim/scene.hpp"

namespace mimic::sim {

struct ExecutionOptions {
  ImpedanceOptions control;
  SimOptions sim;
  double settle = 0.5;           // s holding the first pose before the trajectory starts
  double hold = 1.5;             // s holding the last pose after it ends
  double gripper_force = 20;     // N per finger
  double log_interval = 0.01;    // s between log rows
  bool reflexes = true;          // stop where a Panda would (sim/reflexes.hpp)
};

// One row of the run's log (desired and measured TCP, in the served gripper frame's angles).
struct ExecutionSample {
  double t = 0;  // trajectory time (negative while settling)
  Eigen::Vector3d desired_position, position;
  Eigen::Quaterniond desired_orientation, orientation;  // gripper frame, as served
  double desired_gripper = 0;  // 1 closed
  double finger_width = 0;     // m between the pads
  double obstacle_distance = 0;
  Eigen::Vector3d payload = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  JointVector q, tau;
  bool saturated = false;
};

struct ExecutionReport {
  double position_rms = 0, position_max = 0;        // m, while following
  double orientation_rms = 0, orientation_max = 0;  // rad
  double final_position_error = 0;                  // m, at the end of the hold
  double min_obstacle_distance = 0;                 // m (negative: contact)
  // m: the payload's, from obstacles, while the gripper holds it (+inf: never held, no obstacle)
  double min_payload_obstacle_distance = std::numeric_limits<double>::infinity();
  double joint_limit_margin = 0;                    // rad, smallest while following
  double saturation_time = 0;                       // s with a torque or rate limit clipping (limit_torque)
  double duration = 0;                              // s of trajectory followed
  double simulated_time = 0, wall_time = 0;         // s
  bool has_task = false;
  bool held_task = false;                           // the task ends holding the payload (Scene::held)
  bool success = false;                             // the payload ends inside the goal region
  std::optional<Reflex> reflex;                     // the reflex that stopped the run (then no success)
  Eigen::Vector3d payload_final = Eigen::Vector3d::Zero();
  JointVector start_q = JointVector::Zero();
};

// Throws InputError when the trajectory is empty or starts out of the robot's reach. A reflex
// stops the run where it trips (ExecutionReport::reflex).
ExecutionReport execute(const Trajectory& trajectory, const std::optional<Scene>& scene, const ExecutionOptions& options,
                        std::vector<ExecutionSample>* log = nullptr);

}  // namespace mimic::sim
