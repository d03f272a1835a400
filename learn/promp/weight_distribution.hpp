#pragma once
// A Gaussian over a scaled DMP's position parameters (docs/promp.md, "The form"):
//   theta = [x0 (3), g (3), w_x (B), w_y (B), w_z (B)],  theta ~ N(mu, S + kRidgeShare diag(S)),
// S the sample covariance of the demonstrations' fits (denominator N - 1), its diagonal scaled as
// the ridge (each parameter's at least kRidgeFloor): S has rank N - 1 at most, below the 3 (B + 2)
// dimensions, and the ridge makes it invertible for conditioning, in each parameter's own units and
// in proportion to how much the demonstrations varied it, while adding to a served standard
// deviation about a thousandth of the demonstrations' spread.
#include <Eigen/Core>
#include <vector>

#include "core/skill.hpp"

namespace mimic {

inline constexpr double kRidgeShare = 1e-6;
inline constexpr double kRidgeFloor = 1e-12;

Eigen::VectorXd parameters_of(const Skill& skill);
// The skill `like` with its start, goal and position weights from theta.
Skill with_parameters(const Skill& like, const Eigen::VectorXd& theta);

struct WeightDistribution {
  std::vector<Eigen::VectorXd> samples;  // theta of each demonstration
  Eigen::VectorXd mean;
  Eigen::MatrixXd deviations;  // columns theta_i - mean, over sqrt(N - 1): S = deviations deviations^T
  Eigen::VectorXd ridge;  // per parameter

  static WeightDistribution of(const std::vector<Skill>& fits);
  static WeightDistribution of(std::vector<Eigen::VectorXd> samples);  // at least one, all of one size
  Eigen::MatrixXd covariance() const;  // S + diag(ridge)
  Eigen::Index dimension() const { return mean.size(); }
};

}  // namespace mimic
