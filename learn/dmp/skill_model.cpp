#include "learn/dmp/skill_model.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"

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

// The profile's spline, its quaternions made hemisphere-continuous first.
OrientationSpline continuous_profile(const Skill& s) {
  std::vector<Quat> q = s.profile;
  make_hemisphere_continuous(q);
  return OrientationSpline(s.profile_u, q);
}

}  // namespace

SkillModel::SkillModel(Skill skill) : SkillModel(std::move(skill), nullptr) {}

SkillModel::SkillModel(Skill skill, std::vector<GripNeighbourhood> grip_neighbourhoods)
    : SkillModel(std::move(skill), &grip_neighbourhoods) {}

SkillModel::SkillModel(Skill skill, std::vector<GripNeighbourhood>* given_grips)
    : skill_((check_consistent(skill), std::move(skill))),
      basis_(skill_.params.bases, skill_.params.alpha_s),
      damping_(skill_.params.damping_or_default()),
      profile_(continuous_profile(skill_)) {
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
  // Last: finding them rolls this model out (with no neighbourhoods yet, so the plain path).
  if (!turns_path_at_grips(skill_.params)) return;
  grip_neighbourhoods_ = given_grips ? std::move(*given_grips) : find_grip_neighbourhoods(*this);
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

}  // namespace mimic
