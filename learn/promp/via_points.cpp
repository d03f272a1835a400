#include "learn/promp/via_points.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "learn/promp/response_table.hpp"

namespace mimic {
namespace {

void check(const ViaPoint& v, std::size_t index, double duration) {
  const std::string which = "point " + std::to_string(index + 1) + ": ";
  if (!std::isfinite(v.t) || !(v.t > 0) || v.t > duration)
    throw InputError("via", which + "t=" + std::to_string(v.t) + " s is outside the movement (0, " +
                                std::to_string(duration) + "] s");
  if (!v.position.allFinite() || v.position.cwiseAbs().maxCoeff() > RolloutRequest::kMaxCoordinate)
    throw InputError("via", which + "the position is not finite or beyond 10 m");
  if (!std::isfinite(v.sigma) || v.sigma < 0) throw InputError("via", which + "sigma must be >= 0");
}

// The observations the points and the request's start and goal make: y = H theta + noise.
struct Observations {
  Eigen::MatrixXd H;
  Eigen::VectorXd y, noise;
};

Observations observations(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request) {
  const Skill& m = promp.mean;
  const double duration = request.duration.value_or(m.tau);
  for (std::size_t k = 0; k < points.size(); ++k) check(points[k], k, duration);
  const ResponseTable table(m);
  const int b = table.bases();
  const Eigen::VectorXd& mu = promp.weights.mean;
  const Eigen::Index dim = mu.size();
  const auto rows = static_cast<Eigen::Index>(3 * points.size() + (request.start ? 3 : 0) + (request.goal ? 6 : 0));
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(rows, dim);
  Eigen::VectorXd y(rows), noise = Eigen::VectorXd::Zero(rows);
  Eigen::Index r = 0;
  for (const ViaPoint& v : points) {
    const Eigen::RowVectorXd j = table.row(v.t / duration);
    for (int a = 0; a < 3; ++a, ++r) {
      H(r, a) = j[0];
      H(r, 3 + a) = j[1];
      H.block(r, 6 + a * b, 1, b) = j.tail(b);
      y[r] = v.position[a];
      noise[r] = v.sigma * v.sigma;
    }
  }
  // A named start or goal: its parameter, exactly.
  for (const auto& [value, first] : {std::pair{request.start, 0}, std::pair{request.goal, 3}}) {
    if (!value) continue;
    for (int a = 0; a < 3; ++a, ++r) {
      H(r, first + a) = 1;
      y[r] = (*value)[a];
    }
  }
  // A named goal is also where the movement is at u = 1 (a DMP arrives at tau only as its forcing lets it).
  if (request.goal) {
    const Eigen::RowVectorXd j = table.row(1.0);
    for (int a = 0; a < 3; ++a, ++r) {
      H(r, a) = j[0];
      H(r, 3 + a) = j[1];
      H.block(r, 6 + a * b, 1, b) = j.tail(b);
      y[r] = (*request.goal)[a];
    }
  }
  return {std::move(H), std::move(y), std::move(noise)};
}

// theta' (and Sigma' when asked) given the observations.
ConditionedDistribution conditioned(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request,
                                    bool with_covariance) {
  const Observations o = observations(promp, points, request);
  const Eigen::VectorXd& mu = promp.weights.mean;
  const Eigen::MatrixXd sigma = promp.weights.covariance();
  const Eigen::MatrixXd sht = sigma * o.H.transpose();
  Eigen::MatrixXd gram = o.H * sht;
  gram.diagonal() += o.noise;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(gram);
  ConditionedDistribution out{with_parameters(promp.mean, mu + sht * lu.solve(o.y - o.H * mu)), {}};
  if (with_covariance) {
    out.covariance = sigma - sht * lu.solve(sht.transpose());
    out.covariance = 0.5 * (out.covariance + out.covariance.transpose());  // symmetric to rounding
  }
  return out;
}

}  // namespace

Skill condition_on(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request) {
  if (points.empty()) return promp.mean;
  return conditioned(promp, points, request, false).mean;
}

ConditionedDistribution condition_distribution(const Promp& promp, std::span<const ViaPoint> points,
                                               const RolloutRequest& request) {
  if (points.empty()) return {promp.mean, promp.weights.covariance()};
  return conditioned(promp, points, request, true);
}

}  // namespace mimic
