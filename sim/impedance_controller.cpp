#include "sim/impedance_controller.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace mimic::sim {

ImpedanceController::ImpedanceController(const ArmModel& model, const ImpedanceOptions& options)
    : model_(model), options_(options) {}

void ImpedanceController::reset(const JointVector& posture, const JointVector& last_torque) {
  posture_ = posture;
  tau_ = last_torque;
}

const JointVector& ImpedanceController::update(const JointVector& q, const JointVector& qd, const CartesianTarget& target) {
  const Eigen::Isometry3d& x = forward_kinematics(model_, data_, q);
  const Jacobian& j = tool_jacobian(model_, data_);
  const JointMatrix m = mass_matrix(model_, data_, q);
  const JointVector c = coriolis_torques(model_, data_, q, qd);
  const JointVector g = gravity_torques(model_, data_, q);

  Vector6 error;
  error.head<3>() = x.translation() - target.position;
  Eigen::Quaterniond current(x.linear());
  if (current.coeffs().dot(target.orientation.coeffs()) < 0) current.coeffs() = -current.coeffs();
  const Eigen::Quaterniond qe = current.inverse() * target.orientation;
  error.tail<3>() = -(x.linear() * qe.vec());

  const Vector6 velocity = j * qd;
  Vector6 desired_velocity, desired_acceleration;
  desired_velocity << target.velocity, target.angular_velocity;
  desired_acceleration << target.acceleration, target.angular_acceleration;

  const double kt = options_.translational_stiffness, kr = options_.rotational_stiffness;
  Vector6 stiffness, damping;
  stiffness << kt, kt, kt, kr, kr, kr;
  damping << 2 * std::sqrt(kt) * Eigen::Vector3d::Ones(), 2 * std::sqrt(kr) * Eigen::Vector3d::Ones();

  const Eigen::LDLT<JointMatrix> m_ldlt(m);
  const Eigen::Matrix<double, kArmDof, 6> minv_jt = m_ldlt.solve(j.transpose());
  const Matrix6 lambda = (j * minv_jt + 1e-9 * Matrix6::Identity()).inverse();

  Vector6 force;
  if (options_.law == ImpedanceLaw::paper) {
    force = -stiffness.cwiseProduct(error) - damping.cwiseProduct(velocity);
  } else {
    // The feed-forward of the acceleration the arm must add to what its motion gives already
    // (xdd = J qdd + J' qd): without -J' qd a fast move lags by its centripetal acceleration.
    const Vector6 bias = tool_bias_acceleration(model_, data_, q, qd);
    force = -stiffness.cwiseProduct(error) - damping.cwiseProduct(velocity - desired_velocity) + lambda * (desired_acceleration - bias);
  }

  // The paper's law is tau = J^T F + C qdot + G and nothing more; the tracking law also holds the
  // start posture in the nullspace (a 7-joint arm has one self-motion a Cartesian law leaves free).
  JointVector null = JointVector::Zero();
  if (options_.law == ImpedanceLaw::tracking) {
    const double kn = options_.nullspace_stiffness;
    const JointVector posture = kn * (posture_ - q) - 2 * std::sqrt(kn) * qd;
    // N^T = I - J^T Lambda J M^-1 (M^-1 J^T = minv_jt, so J M^-1 = minv_jt^T).
    null = posture - j.transpose() * (lambda * (minv_jt.transpose() * posture));
  }

  // The joint torque and torque-rate limits are the robot's, under either law (a Panda refuses
  // commands beyond them), not part of the control law.
  JointVector tau = j.transpose() * force + null + c + g;
  // libfranka filters what the callback returns before it is sent (and checked by the robot).
  if (options_.cutoff_frequency < 1000) {
    const double gain = options_.dt / (options_.dt + 1 / (2 * std::numbers::pi * options_.cutoff_frequency));
    tau = gain * tau + (1 - gain) * tau_;
  }
  status_.saturated = false;
  if (options_.limit_torque) {
    const double step = options_.max_torque_rate * options_.dt;
    for (int i = 0; i < kArmDof; ++i) {
      const double limited = std::clamp(std::clamp(tau[i], tau_[i] - step, tau_[i] + step), -model_.max_effort[i],
                                        model_.max_effort[i]);
      status_.saturated |= limited != tau[i];
      tau[i] = limited;
    }
  }
  tau_ = tau;
  status_.tool = x;
  status_.twist = velocity;
  status_.position_error = error.head<3>();
  status_.orientation_error = current.angularDistance(target.orientation);
  return tau_;
}

}  // namespace mimic::sim
