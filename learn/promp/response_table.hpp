#pragma once
// The scaled DMP's position as a linear function of its parameters (docs/promp.md, "The form").
//
// With T = I and r = 0 (a rollout at the skill's own start and goal) every axis follows
//   x''(u) = K (g - x) - D x'(u) + sum_i w_i shape_i(s(u)),  x(0) = x0, x'(0) = 0  (u = t / tau),
// which is linear in (x0, g, w):  x(u) = (1 - c(u)) x0 + c(u) g + sum_i phi_i(u) w_i, the same
// c and phi for every axis and every tau. This table holds c and phi over phase time, integrated
// once by RK4 in steps of kStep, and read back linearly.
#include <Eigen/Core>
#include <vector>

#include "core/skill.hpp"

namespace mimic {

class ResponseTable {
 public:
  static constexpr double kStep = 1e-3;  // phase time
  static constexpr double kSpan = 1.3;   // u covered (a rollout settles for at most 0.1 tau past 1)

  ResponseTable(int bases, double alpha_s, double stiffness, double damping);
  explicit ResponseTable(const Skill& skill)
      : ResponseTable(skill.params.bases, skill.params.alpha_s, skill.params.stiffness,
                      skill.params.damping_or_default()) {}

  int bases() const { return bases_; }
  // Row [1 - c(u), c(u), phi_1(u) .. phi_B(u)] at phase time u (clamped to [0, kSpan]).
  Eigen::RowVectorXd row(double u) const;

 private:
  int bases_;
  Eigen::MatrixXd values_;  // nodes x (B + 2)
};

}  // namespace mimic
