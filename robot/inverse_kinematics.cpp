#include "robot/inverse_kinematics.hpp"

#include <algorithm>
#include <random>

namespace mimic::robot {

double joint_limit_margin(const ArmModel& m, const JointVector& q) {
  return std::min((q - m.lower).minCoeff(), (m.upper - q).minCoeff());
}

std::optional<IkSolution> solve_ik(const ArmModel& m, const Eigen::Isometry3d& target, const JointVector& seed) {
  ArmData d;
  JointVector q = seed.cwiseMax(m.lower).cwiseMin(m.upper);
  const double lambda2 = 1e-4;
  for (int it = 0; it < 300; ++it) {
    const Eigen::Isometry3d& x = forward_kinematics(m, d, q);
    Vector6 e;
    e.head<3>() = target.translation() - x.translation();
    const Eigen::AngleAxisd r(target.linear() * x.linear().transpose());
    e.tail<3>() = r.axis() * r.angle();
    if (e.head<3>().norm() < 1e-4 && r.angle() < 1e-3) {
      return IkSolution{q, e.head<3>().norm(), r.angle(), joint_limit_margin(m, q)};
    }
    const Jacobian& j = tool_jacobian(m, d);
    const Matrix6 jjt = j * j.transpose() + lambda2 * Matrix6::Identity();
    JointVector dq = j.transpose() * jjt.ldlt().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > 0.3) dq *= 0.3 / largest;  // small steps keep the linearization honest
    q = (q + dq).cwiseMax(m.lower).cwiseMin(m.upper);
  }
  return std::nullopt;
}

std::vector<JointVector> spread_seeds(const ArmModel& m, int count) {
  std::vector<JointVector> seeds;
  std::mt19937 rng(12345);
  for (int k = 0; k < count; ++k) {
    JointVector q;
    for (int i = 0; i < kArmDof; ++i) {
      const double mid = 0.5 * (m.lower[i] + m.upper[i]), half = 0.5 * (m.upper[i] - m.lower[i]);
      q[i] = mid + 0.8 * half * std::uniform_real_distribution<double>(-1, 1)(rng);
    }
    seeds.push_back(q);
  }
  return seeds;
}

std::optional<IkSolution> solve_ik_best(const ArmModel& m, const Eigen::Isometry3d& target,
                                        const std::vector<JointVector>& seeds) {
  std::vector<JointVector> all = seeds;
  // The ready pose, and a fixed spread (deterministic: the same start every run).
  all.push_back((JointVector() << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished());
  for (const JointVector& q : spread_seeds(m, 24)) all.push_back(q);
  std::optional<IkSolution> best;
  for (const JointVector& seed : all) {
    auto s = solve_ik(m, target, seed);
    if (s && (!best || s->limit_margin > best->limit_margin)) best = s;
  }
  return best;
}

}  // namespace mimic::robot
