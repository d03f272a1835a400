#pragma once
// Cartesian impedance control at 1 kHz, the law of Franka's example controllers with the
// trajectory terms a tracking task needs (docs/simulator.md, "Controller"):
//   tau = J^T (-K e - D (xd - xd_des) + Lambda (xdd_des - J' qd)) + N^T tau_posture + C qd + G
// e: position error and quaternion orientation error (e_o = -R vec(Q^-1 Q_des)); Lambda the
// operational-space inertia (J M^-1 J^T)^-1; N^T = I - J^T Lambda J M^-1 the dynamically
// consistent nullspace projector (the damped-pseudoinverse one leaks: 23 mm measured);
// tau_posture = k_n (q_n - q) - 2 sqrt(k_n) qd. The paper's law, exactly:
//   tau = J^T (-K e - D xd) + C qd + G   (damping on the absolute velocity, no feed-forward, no
// posture term), selectable to show what it costs. The command is not clipped to the robot's
// torque and torque-rate limits by default: a Panda stops with a reflex instead (sim/reflexes.hpp);
// limit_torque clips it as libfranka's limit_rate option does.
#include <Eigen/Geometry>

#include "robot/arm_model.hpp"

namespace mimic::sim {

using robot::ArmData;
using robot::ArmModel;
using robot::Jacobian;
using robot::JointMatrix;
using robot::JointVector;
using robot::kArmDof;
using robot::Matrix6;
using robot::Vector6;

enum class ImpedanceLaw {
  tracking,  // -D (xd - xd_des) + Lambda (xdd_des - J' qd)
  paper,     // -D xd, no feed-forward, no nullspace posture term (the paper's, exactly)
};

struct ImpedanceOptions {
  double translational_stiffness = 600;  // N/m
  double rotational_stiffness = 40;      // Nm/rad (effective K/2 per rad: |vec(Q_e)| = sin(theta/2))
  double nullspace_stiffness = 10;       // Nm/rad (tracking law only)
  ImpedanceLaw law = ImpedanceLaw::tracking;
  bool limit_torque = false;       // clip to the torque and torque-rate limits (libfranka's limit_rate)
  // libfranka's first-order low-pass on the commanded torque (robot.control's cutoff_frequency,
  // kDefaultCutoffFrequency = 100 Hz); 1000 or more: none.
  double cutoff_frequency = 100;
  double max_torque_rate = 1000;  // Nm/s
  double dt = 0.001;
};

struct CartesianTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // base frame
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();
};

struct ControlStatus {
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // measured TCP pose
  Eigen::Vector3d position_error = Eigen::Vector3d::Zero();  // p - p_des
  double orientation_error = 0;                              // rad, angle between Q and Q_des
  Vector6 twist = Vector6::Zero();                           // measured tool velocity J qd (linear, angular)
  bool saturated = false;                                    // a torque or rate limit clipped the command
};

class ImpedanceController {
 public:
  explicit ImpedanceController(const ArmModel& model, const ImpedanceOptions& options = {});
  // The posture the nullspace term holds, and the torque last commanded (the rate limit's start).
  void reset(const JointVector& posture, const JointVector& last_torque);
  // The joint torques for this tick, gravity included (a simulator must add it, the robot does).
  const JointVector& update(const JointVector& q, const JointVector& qd, const CartesianTarget& target);
  const ControlStatus& status() const { return status_; }
  const ImpedanceOptions& options() const { return options_; }

 private:
  const ArmModel& model_;
  ImpedanceOptions options_;
  ArmData data_;
  JointVector posture_ = JointVector::Zero(), tau_ = JointVector::Zero();
  ControlStatus status_;
};

}  // namespace mimic::sim
