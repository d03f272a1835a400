// The controller's arm model against the published DH table, finite differences, and Bullet's
// own forward dynamics of the multibody built from the same URDF.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "robot/arm_model.hpp"
#include "sim/panda_sim.hpp"

namespace mimic::sim {
using namespace mimic::robot;
namespace {

constexpr double pi = std::numbers::pi;

// Craig's modified DH: T = Rx(alpha) Tx(a) Rz(q) Tz(d) (docs/simulator.md, "One description").
Eigen::Isometry3d dh(double a, double d, double alpha, double q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  t.translate(Eigen::Vector3d(a, 0, 0));
  t.rotate(Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, d));
  return t;
}

Eigen::Isometry3d dh_tcp(const JointVector& q) {
  const double table[7][3] = {{0, 0.333, 0},         {0, 0, -pi / 2},    {0, 0.316, pi / 2}, {0.0825, 0, pi / 2},
                              {-0.0825, 0.384, -pi / 2}, {0, 0, pi / 2}, {0.088, 0, pi / 2}};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) t = t * dh(table[i][0], table[i][1], table[i][2], q[i]);
  t = t * dh(0, 0.107, 0, 0);                                         // flange
  t.rotate(Eigen::AngleAxisd(-pi / 4, Eigen::Vector3d::UnitZ()));      // hand
  t.translate(Eigen::Vector3d(0, 0, 0.1034));                           // TCP
  return t;
}

JointVector random_q(std::mt19937& rng, const ArmModel& m) {
  JointVector q;
  for (int i = 0; i < kArmDof; ++i) q[i] = std::uniform_real_distribution<double>(m.lower[i], m.upper[i])(rng);
  return q;
}

JointVector ready() { return (JointVector() << 0, -pi / 4, 0, -3 * pi / 4, 0, pi / 2, pi / 4).finished(); }

TEST(ArmModel, ForwardKinematicsEqualsTheDhTable) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  std::mt19937 rng(7);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = random_q(rng, m);
    const Eigen::Isometry3d a = forward_kinematics(m, d, q), b = dh_tcp(q);
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-12);
    EXPECT_LT((a.linear() - b.linear()).norm(), 1e-12);
  }
  // The ready pose of the fact sheet: TCP (0.3069, 0, 0.4869), pointing down.
  const Eigen::Isometry3d r = forward_kinematics(m, d, ready());
  EXPECT_NEAR(r.translation().x(), 0.3069, 1e-4);
  EXPECT_NEAR(r.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(r.translation().z(), 0.4869, 1e-4);
  EXPECT_LT((r.linear() - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm(), 1e-9);
}

TEST(ArmModel, JacobianEqualsFiniteDifferences) {
  const ArmModel& m = ArmModel::panda();
  ArmData d, e;
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const JointVector q = random_q(rng, m);
    const Eigen::Isometry3d t = forward_kinematics(m, d, q);
    const Jacobian j = tool_jacobian(m, d);
    for (int i = 0; i < kArmDof; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d tp = forward_kinematics(m, e, qp), tm = forward_kinematics(m, e, qm);
      const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * h);
      const Eigen::AngleAxisd w(tp.linear() * tm.linear().transpose());
      EXPECT_LT((j.col(i).head<3>() - v).norm(), 1e-8) << "joint " << i;
      EXPECT_LT((j.col(i).tail<3>() - w.axis() * w.angle() / (2 * h)).norm(), 1e-8) << "joint " << i;
    }
    (void)t;
  }
}

TEST(ArmModel, BiasAccelerationIsJacobianRateTimesVelocity) {
  // J' qd = d/dt (J(q + t qd)) qd at t = 0, by central differences.
  const ArmModel& m = ArmModel::panda();
  ArmData d, e;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> speed(-1.5, 1.5);
  const double h = 1e-6;
  for (int k = 0; k < 30; ++k) {
    const JointVector q = random_q(rng, m);
    JointVector qd;
    for (int i = 0; i < kArmDof; ++i) qd[i] = speed(rng);
    forward_kinematics(m, d, q);
    const Vector6 bias = tool_bias_acceleration(m, d, q, qd);
    forward_kinematics(m, e, q + h * qd);
    const Jacobian jp = tool_jacobian(m, e);
    forward_kinematics(m, e, q - h * qd);
    const Jacobian jm = tool_jacobian(m, e);
    EXPECT_LT((bias - (jp - jm) / (2 * h) * qd).norm(), 1e-6) << k;
  }
}

TEST(ArmModel, MassMatrixIsSymmetricPositiveDefinite) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    const JointMatrix mm = mass_matrix(m, d, random_q(rng, m));
    EXPECT_LT((mm - mm.transpose()).norm(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<JointMatrix>(mm).eigenvalues().minCoeff(), 0.0);
  }
}

// Bullet integrates qd += dt qdd (semi-implicit Euler), so one step's velocity change over dt is
// its forward-dynamics acceleration; the model's M^-1 (tau - C qd - G) must equal it.
TEST(ArmModel, DynamicsEqualBulletsForwardDynamics) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  SimOptions o;
  o.freeze_fingers = true;  // fingers welded to the hand, as the model lumps them
  o.time_step = 1e-4;
  PandaSim sim(panda_description(), o);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  double worst = 0, largest = 0;
  for (int k = 0; k < 100; ++k) {
    // Inside the limits, away from them, so no limit constraint acts.
    JointVector q, qd, tau;
    for (int i = 0; i < kArmDof; ++i) {
      const double mid = 0.5 * (m.lower[i] + m.upper[i]), half = 0.4 * (m.upper[i] - m.lower[i]);
      q[i] = mid + half * unit(rng);
      qd[i] = 1.5 * unit(rng);
      tau[i] = 0.5 * m.max_effort[i] * unit(rng);
    }
    sim.set_arm_state(q, qd);
    sim.apply_arm_torque(tau);
    sim.step();
    const JointVector qdd_bullet = (sim.qd() - qd) / o.time_step;
    const JointVector qdd_model =
        mass_matrix(m, d, q).ldlt().solve(tau - coriolis_torques(m, d, q, qd) - gravity_torques(m, d, q));
    worst = std::max(worst, (qdd_bullet - qdd_model).cwiseAbs().maxCoeff());
    largest = std::max(largest, qdd_model.cwiseAbs().maxCoeff());
  }
  std::printf("worst qdd mismatch %.3g rad/s^2 (largest |qdd| %.1f)\n", worst, largest);
  EXPECT_LT(worst, 1e-5) << "largest |qdd| " << largest;
  EXPECT_GT(largest, 10.0);  // the test moved the arm hard
}

}  // namespace
}  // namespace mimic::sim
