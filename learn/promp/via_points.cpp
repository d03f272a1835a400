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

}  // namespace

Skill condition_on(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request) {
  const Skill& m = promp.mean;
  if (points.empty()) return m;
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
  const Eigen::MatrixXd sigma = promp.weights.covariance();
  const Eigen::MatrixXd sht = sigma * H.transpose();
  Eigen::MatrixXd gram = H * sht;
  gram.diagonal() += noise;
  const Eigen::VectorXd theta = mu + sht * gram.fullPivLu().solve(y - H * mu);
  return with_parameters(m, theta);
}

}  // namespace mimic
