#include "learn/dmp/skill_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "learn/dmp/finite_difference.hpp"

namespace mimic {
namespace {

void check_consistent(const Skill& s) {
  if (s.position_weights.cols() != s.params.bases || s.orientation_weights.cols() != s.params.bases)
    throw InputError("position.weights", "must have one column per basis function");
  if (s.params.orientation == OrientationMode::euler && s.euler_weights.cols() != s.params.bases)
    throw InputError("orientation.euler_weights", "must have one column per basis function with orientation euler");
  if (s.profile.size() != s.profile_u.size() || s.profile.size() < 2)
    throw InputError("orientation.profile", "needs at least 2 samples");
  if (!(s.tau > 0)) throw InputError("tau", "must be positive");
}

}  // namespace

SkillModel::SkillModel(Skill skill)
    : skill_((check_consistent(skill), std::move(skill))),
      basis_(skill_.params.bases, skill_.params.alpha_s),
      damping_(skill_.params.damping_or_default()) {
  const int b = basis_.size();
  std::vector<double> g(static_cast<std::size_t>(b)), dg(static_cast<std::size_t>(b));
  const int nodes = static_cast<int>(kTableSpan * kNodesPerUnit) + 1;
  table_.resize(static_cast<std::size_t>(nodes));
  for (int k = 0; k < nodes; ++k) {
    const double u = static_cast<double>(k) / kNodesPerUnit;
    const double s = basis_.phase(u);
    const auto [first, last] = basis_.shape_and_derivative(s, g.data(), dg.data());
    const double ds_du = -basis_.alpha_s() * s;
    auto& node = table_[static_cast<std::size_t>(k)];
    for (int c = 0; c < kForcingChannels; ++c) {
      const auto& w = weights(c);
      double v = 0, dv = 0;
      for (int i = first; i < last; ++i) {
        v += w(c % 3, i) * g[static_cast<std::size_t>(i)];
        dv += w(c % 3, i) * dg[static_cast<std::size_t>(i)];
      }
      node[static_cast<std::size_t>(c)] = v;
      node[static_cast<std::size_t>(kForcingChannels + c)] = dv * ds_du;
    }
  }

  // Orientation profile: geodesic between the demo's samples, with the angular velocity from
  // five-point differences of the samples, interpolated linearly.
  profile_q_ = skill_.profile;
  make_hemisphere_continuous(profile_q_);
  const auto& u = skill_.profile_u;
  const std::size_t n = profile_q_.size();
  profile_w_.assign(n, Vec3::Zero());
  profile_step_.resize(n - 1);
  profile_inv_du_.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    profile_step_[i] = quat_log(profile_q_[i].conjugate() * profile_q_[i + 1]);
    profile_inv_du_[i] = 1 / (u[i + 1] - u[i]);
  }
  profile_cell_scale_ = kProfileCells / (u.back() - u.front());
  if (n >= 3) {
    profile_w_ = angular_velocities(Differentiator(u), profile_q_);
  } else {
    profile_w_[0] = profile_w_[1] = rotation_between(profile_q_[0], profile_q_[1]) / (u[1] - u[0]);
  }
  cell_segment_.resize(kProfileCells);
  std::size_t seg = 0;
  for (int c = 0; c < kProfileCells; ++c) {
    const double uc = u.front() + (u.back() - u.front()) * c / kProfileCells;
    while (seg + 2 < n && u[seg + 1] <= uc) ++seg;
    cell_segment_[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(seg);
  }
}

const Eigen::Matrix<double, 3, Eigen::Dynamic>& SkillModel::weights(int channel) const {
  if (channel < 3) return skill_.position_weights;
  return skill_.params.orientation == OrientationMode::euler ? skill_.euler_weights : skill_.orientation_weights;
}

void SkillModel::forcing_exact(double u, Forcing& out) const {
  std::vector<double> g(static_cast<std::size_t>(basis_.size()));
  basis_.shape(basis_.phase(u), g.data());
  for (int c = 0; c < kForcingChannels; ++c) {
    const auto& w = weights(c);
    double v = 0;
    for (int i = 0; i < basis_.size(); ++i) v += w(c % 3, i) * g[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(c)] = v;
  }
}

void SkillModel::profile(double u, Quat& q, Vec3& omega_u) const {
  const auto& us = skill_.profile_u;
  const std::size_t n = profile_q_.size();
  if (!(u > us.front())) {
    q = profile_q_.front();
    omega_u.setZero();
    return;
  }
  if (!(u < us.back())) {
    q = profile_q_.back();
    omega_u.setZero();
    return;
  }
  const auto cell = std::min(static_cast<std::size_t>((u - us.front()) * profile_cell_scale_),
                             static_cast<std::size_t>(kProfileCells - 1));
  std::size_t k = cell_segment_[cell];
  while (k + 2 < n && us[k + 1] <= u) ++k;
  const double f = (u - us[k]) * profile_inv_du_[k];
  q = profile_q_[k] * quat_exp(f * profile_step_[k]);
  omega_u = (1 - f) * profile_w_[k] + f * profile_w_[k + 1];
}

}  // namespace mimic
