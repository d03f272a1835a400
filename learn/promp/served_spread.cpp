#include "learn/promp/served_spread.hpp"

#include <algorithm>

#include "learn/dmp/spatial_scaling.hpp"

namespace mimic {
namespace {

// The mean-frame position covariance at phase u.
Mat3 position_covariance(const WeightDistribution& w, const ResponseTable& table, double u) {
  const Eigen::RowVectorXd j = table.row(u);
  const int b = table.bases();
  const Eigen::Index n = w.deviations.cols();
  Eigen::Matrix<double, 3, Eigen::Dynamic> jd(3, n);
  for (int a = 0; a < 3; ++a)
    jd.row(a) = j[0] * w.deviations.row(a) + j[1] * w.deviations.row(3 + a) +
                j.tail(b) * w.deviations.middleRows(6 + a * b, b);
  Mat3 cov = jd * jd.transpose();
  // The ridge's share.
  for (int a = 0; a < 3; ++a)
    cov(a, a) += j[0] * j[0] * w.ridge[a] + j[1] * j[1] * w.ridge[3 + a] +
                 j.tail(b).array().square().matrix().dot(w.ridge.segment(6 + a * b, b));
  return cov;
}

// The same from a full covariance over theta (a conditioned one).
Mat3 position_covariance(const Eigen::MatrixXd& sigma, const ResponseTable& table, double u) {
  const Eigen::RowVectorXd j = table.row(u);
  const int b = table.bases();
  Eigen::Matrix<double, 3, Eigen::Dynamic> J = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, sigma.cols());
  for (int a = 0; a < 3; ++a) {
    J(a, a) = j[0];
    J(a, 3 + a) = j[1];
    J.block(a, 6 + a * b, 1, b) = j.tail(b);
  }
  return J * sigma * J.transpose();
}

Vec3 orientation_std_at(const Promp& p, double u) {
  const auto& us = p.profile_u;
  if (u <= us.front()) return p.orientation_std.front();
  if (u >= us.back()) return p.orientation_std.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(us.begin(), us.end(), u) - us.begin()) - 1;
  const double f = (u - us[k]) / (us[k + 1] - us[k]);
  return (1 - f) * p.orientation_std[k] + f * p.orientation_std[k + 1];
}

// Each sample's spread: the position's from covariance_at(table, u) in the frame of `m`.
template <class CovarianceAt>
std::vector<SampleSpread> spread_of(const Promp& promp, const Skill& m, const RolloutRequest& request,
                                    const Trajectory& trajectory, CovarianceAt&& covariance_at) {
  const ResponseTable table(m);
  const Vec3 start = request.start.value_or(m.start), goal = request.goal.value_or(m.goal);
  const Mat3 T = spatial_scaling(m.goal - m.start, m.extent, goal - start).transform;
  const double duration = request.duration.value_or(m.tau);
  std::vector<SampleSpread> out;
  out.reserve(trajectory.size());
  for (const TrajectorySample& s : trajectory.samples) {
    const double u = s.t / duration;
    const Mat3 cov = T * covariance_at(table, u) * T.transpose();
    out.push_back({cov.diagonal().cwiseMax(0).cwiseSqrt(), orientation_std_at(promp, u)});
  }
  return out;
}

}  // namespace

SampleSpread mean_frame_spread(const Promp& promp, const ResponseTable& table, double u) {
  return {position_covariance(promp.weights, table, u).diagonal().cwiseSqrt(), orientation_std_at(promp, u)};
}

std::vector<SampleSpread> served_spread(const Promp& promp, const RolloutRequest& request, const Trajectory& trajectory) {
  return spread_of(promp, promp.mean, request, trajectory,
                   [&](const ResponseTable& table, double u) { return position_covariance(promp.weights, table, u); });
}

std::vector<SampleSpread> served_spread(const Promp& promp, const ConditionedDistribution& given,
                                        const RolloutRequest& request, const Trajectory& trajectory) {
  return spread_of(promp, given.mean, request, trajectory,
                   [&](const ResponseTable& table, double u) { return position_covariance(given.covariance, table, u); });
}

}  // namespace mimic
