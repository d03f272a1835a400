#include "learn/promp/weight_distribution.hpp"

#include <algorithm>
#include <cmath>

namespace mimic {

Eigen::VectorXd parameters_of(const Skill& skill) {
  const Eigen::Index b = skill.position_weights.cols();
  Eigen::VectorXd theta(6 + 3 * b);
  theta.head<3>() = skill.start;
  theta.segment<3>(3) = skill.goal;
  for (Eigen::Index a = 0; a < 3; ++a) theta.segment(6 + a * b, b) = skill.position_weights.row(a).transpose();
  return theta;
}

Skill with_parameters(const Skill& like, const Eigen::VectorXd& theta) {
  Skill out = like;
  const Eigen::Index b = like.position_weights.cols();
  out.start = theta.head<3>();
  out.goal = theta.segment<3>(3);
  for (Eigen::Index a = 0; a < 3; ++a) out.position_weights.row(a) = theta.segment(6 + a * b, b).transpose();
  return out;
}

WeightDistribution WeightDistribution::of(const std::vector<Skill>& fits) {
  std::vector<Eigen::VectorXd> samples;
  for (const Skill& s : fits) samples.push_back(parameters_of(s));
  return of(std::move(samples));
}

WeightDistribution WeightDistribution::of(std::vector<Eigen::VectorXd> samples) {
  WeightDistribution d;
  d.samples = std::move(samples);
  const auto n = static_cast<Eigen::Index>(d.samples.size());
  d.mean = Eigen::VectorXd::Zero(d.samples.front().size());
  for (const auto& s : d.samples) d.mean += s;
  d.mean /= static_cast<double>(n);
  d.deviations.resize(d.mean.size(), n);
  const double norm = n > 1 ? std::sqrt(static_cast<double>(n - 1)) : 1.0;
  for (Eigen::Index i = 0; i < n; ++i) d.deviations.col(i) = (d.samples[static_cast<std::size_t>(i)] - d.mean) / norm;
  const Eigen::VectorXd variance = d.deviations.rowwise().squaredNorm();
  d.ridge = (kRidgeShare * variance).cwiseMax(kRidgeFloor);
  return d;
}

Eigen::MatrixXd WeightDistribution::covariance() const {
  Eigen::MatrixXd s = deviations * deviations.transpose();
  s.diagonal() += ridge;
  return s;
}

}  // namespace mimic
