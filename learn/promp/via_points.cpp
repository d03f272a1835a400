#include "learn/promp/via_points.hpp"

#include <Eigen/LU>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "learn/dmp/grip_approach.hpp"
#include "learn/dmp/spatial_scaling.hpp"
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

// Where the request sends the mean's movement: x = x0' + T (X - x0) + r b(u)
// (learn/dmp/spatial_scaling.hpp), x0 and X the mean's start and mean-frame path. A via-point
// names x; the distribution is over X. The identity where the request names neither start nor
// goal (a request to the library: the start and goal then vary as the demonstrations' did).
struct RequestFrame {
  bool moved = false;  // the request names a start or a goal
  Vec3 start, mean_start;
  Mat3 transform_inverse = Mat3::Identity();
  double scale = 1;  // |T|: T = scale R
  Vec3 residual = Vec3::Zero();
  // x at phase u, back in the mean's frame (its sigma divided by the scale).
  Vec3 to_mean(const Vec3& x, double u) const {
    return moved ? Vec3(mean_start + transform_inverse * (x - start - blend(u) * residual)) : x;
  }
};

RequestFrame request_frame(const Skill& m, const RolloutRequest& request) {
  RequestFrame f;
  if (!request.start && !request.goal) return f;
  f.moved = true;
  f.start = request.start.value_or(m.start);
  f.mean_start = m.start;
  const SpatialScaling s = spatial_scaling(m.goal - m.start, m.extent, request.goal.value_or(m.goal) - f.start);
  // T = 0 where the new goal is the new start: the movement is scaled to nothing and stays there.
  f.scale = std::cbrt(std::abs(s.transform.determinant()));
  if (!(f.scale > 1e-9))
    throw InputError("via", "the request's start and goal are the same point: the movement stays at its start and passes no via-point");
  f.transform_inverse = s.transform.inverse();
  f.residual = s.residual;
  return f;
}

// `served`: the mean's rollout reset to the request, where its skill turns the path near the
// grips (a point there is turned back first); none where it does not.
Observations observations(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request,
                          const Rollout* served) {
  const Skill& m = promp.mean;
  const double duration = request.duration.value_or(m.tau);
  for (std::size_t k = 0; k < points.size(); ++k) check(points[k], k, duration);
  const RequestFrame frame = request_frame(m, request);
  const ResponseTable table(m);
  const int b = table.bases();
  const Eigen::VectorXd& mu = promp.weights.mean;
  const Eigen::Index dim = mu.size();
  const auto rows = static_cast<Eigen::Index>(3 * points.size() + (frame.moved ? 9 : 0));
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(rows, dim);
  Eigen::VectorXd y(rows), noise = Eigen::VectorXd::Zero(rows);
  Eigen::Index r = 0;
  const auto position_rows = [&](double u, const Vec3& at, double sigma) {
    const Eigen::RowVectorXd j = table.row(u);
    for (int a = 0; a < 3; ++a, ++r) {
      H(r, a) = j[0];
      H(r, 3 + a) = j[1];
      H.block(r, 6 + a * b, 1, b) = j.tail(b);
      y[r] = at[a];
      noise[r] = sigma * sigma;
    }
  };
  for (const ViaPoint& v : points) {
    const double u = v.t / duration;
    position_rows(u, frame.to_mean(served ? served->plain_position(v.position, u) : v.position, u), v.sigma / frame.scale);
  }
  if (frame.moved) {
    // The spatial scaling carries the movement to the request's start and goal from the mean's
    // own: so those stay the mean's, and so does where it is at u = 1 (a DMP arrives at tau only
    // as its forcing lets it). A via-point on the plain path then leaves it unchanged.
    for (int first : {0, 3})
      for (int a = 0; a < 3; ++a, ++r) {
        H(r, first + a) = 1;
        y[r] = mu[first + a];
      }
    const Eigen::RowVectorXd j = table.row(1.0);
    Eigen::VectorXd arrival = Eigen::VectorXd::Zero(3);
    for (int a = 0; a < 3; ++a)
      arrival[a] = j[0] * mu[a] + j[1] * mu[3 + a] + j.tail(b).dot(mu.segment(6 + a * b, b));
    position_rows(1.0, Vec3(arrival), 0);
  }
  return {std::move(H), std::move(y), std::move(noise)};
}

// theta' (and Sigma' when asked) given the observations.
ConditionedDistribution conditioned(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request,
                                    bool with_covariance, const SkillModel* mean_model) {
  // Near the grips the served path is the plain one turned as the hand (learn/dmp/grip_approach.hpp),
  // by the mean's turn for this request.
  std::optional<SkillModel> compiled;
  std::optional<Rollout> served;
  if (turns_path_at_grips(promp.mean.params)) {
    if (!mean_model) mean_model = &compiled.emplace(promp.mean);
    served.emplace(*mean_model);
    served->reset(request);
  }
  const Observations o = observations(promp, points, request, served ? &*served : nullptr);
  const Eigen::VectorXd& mu = promp.weights.mean;
  const Eigen::MatrixXd sigma = promp.weights.covariance();
  const Eigen::MatrixXd sht = sigma * o.H.transpose();
  Eigen::MatrixXd gram = o.H * sht;
  gram.diagonal() += o.noise;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(gram);
  ConditionedDistribution out{with_parameters(promp.mean, mu + sht * lu.solve(o.y - o.H * mu)), {}, {}};
  if (mean_model) out.mean_grips = mean_model->grip_neighbourhoods();
  if (with_covariance) {
    out.covariance = sigma - sht * lu.solve(sht.transpose());
    out.covariance = 0.5 * (out.covariance + out.covariance.transpose());  // symmetric to rounding
  }
  return out;
}

}  // namespace

Skill condition_on(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request) {
  if (points.empty()) return promp.mean;
  return conditioned(promp, points, request, false, nullptr).mean;
}

SkillModel compiled_mean(ConditionedDistribution conditioned) {
  if (!conditioned.mean_grips) return SkillModel(std::move(conditioned.mean));
  return SkillModel(std::move(conditioned.mean), std::move(*conditioned.mean_grips));
}

SkillModel conditioned_model(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request,
                             const SkillModel* mean_model) {
  if (points.empty()) return SkillModel(promp.mean);
  return compiled_mean(conditioned(promp, points, request, false, mean_model));
}

ConditionedDistribution condition_distribution(const Promp& promp, std::span<const ViaPoint> points,
                                               const RolloutRequest& request, const SkillModel* mean_model) {
  if (points.empty()) return {promp.mean, promp.weights.covariance(), {}};
  return conditioned(promp, points, request, true, mean_model);
}

}  // namespace mimic
