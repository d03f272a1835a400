#pragma once
// SkillModel: a Skill compiled for fast rollouts; immutable and shareable between threads.
//
// The forcing terms depend on the phase only, so they are tabulated once per skill over phase
// time u = t / tau in [0, kTableSpan] with their exact derivatives, and read back by cubic
// Hermite interpolation (error below 2e-6 of the forcing's size, checked by a test against the
// exact sum of Gaussians). That keeps a rollout step free of exp() calls: thirty Gaussians per
// RK4 stage would cost more than the whole step budget.
#include <array>
#include <cstdint>
#include <vector>

#include "core/skill.hpp"
#include "learn/dmp/basis.hpp"
#include "learn/dmp/grip_approach.hpp"
#include "learn/dmp/orientation_spline.hpp"

namespace mimic {

// Position x y z, then rotation x y z (quaternion DMP) or yaw pitch roll (orientation=euler).
inline constexpr int kForcingChannels = 6;
using Forcing = std::array<double, kForcingChannels>;

class SkillModel {
 public:
  static constexpr double kTableSpan = 3.0;  // u covered by the table (rollouts may run past tau)
  static constexpr int kNodesPerUnit = 512;

  explicit SkillModel(Skill skill);
  // With the grip neighbourhoods given, not found from this skill's own rollout: a skill
  // conditioned on via-points turns its path about its distribution mean's grip points, the ones
  // its via-points were taken back by (learn/promp/via_points.hpp).
  SkillModel(Skill skill, std::vector<GripNeighbourhood> grip_neighbourhoods);

  const Skill& skill() const { return skill_; }
  const Basis& basis() const { return basis_; }
  double stiffness() const { return skill_.params.stiffness; }
  double damping() const { return damping_; }

  // Forcing values s * sum(w psi) / sum(psi) at phase time u (>= 0) for the first Channels
  // channels (3: position only; 6: position and rotation).
  template <int Channels = kForcingChannels>
  void forcing(double u, Forcing& out) const;
  void forcing_exact(double u, Forcing& out) const;

  // The demo's orientation at phase time u (clamped to [0, 1]) and its angular velocity
  // d(rotation)/du in the world frame (radians per unit of u): a C2 spline through the demo's
  // samples (learn/dmp/orientation_spline.hpp), so angular velocity and acceleration are continuous.
  void profile(double u, Quat& q, Vec3& omega_u) const { profile_.evaluate(u, q, omega_u); }
  const OrientationSpline& profile_spline() const { return profile_; }

  // orientation=euler: the demo's first and last hand angles (yaw, pitch, roll); zero otherwise.
  const Vec3& euler_start() const { return skill_.euler_start; }
  const Vec3& euler_goal() const { return skill_.euler_goal; }

  // Where rollouts turn the path as the hand near its grips (learn/dmp/grip_approach.hpp): empty
  // unless the skill does.
  const std::vector<GripNeighbourhood>& grip_neighbourhoods() const { return grip_neighbourhoods_; }

 private:
  // given_grips: the neighbourhoods to keep; null: found from this model's own rollout.
  SkillModel(Skill skill, std::vector<GripNeighbourhood>* given_grips);
  const Eigen::Matrix<double, 3, Eigen::Dynamic>& weights(int channel) const;

  Skill skill_;
  Basis basis_;
  double damping_;
  // Per node: 6 values then 6 derivatives d/du.
  std::vector<std::array<double, 2 * kForcingChannels>> table_;
  OrientationSpline profile_;  // through the demo's orientation samples (hemisphere-continuous)
  std::vector<GripNeighbourhood> grip_neighbourhoods_;  // from the model's own rollout, built last
};

// Inline, with the channel count fixed at compile time: called twice per rollout sub-step.
template <int Channels>
inline void SkillModel::forcing(double u, Forcing& out) const {
  static_assert(Channels == 3 || Channels == kForcingChannels);
  const double x = u * kNodesPerUnit;
  const auto last = static_cast<double>(table_.size() - 1);
  if (!(x < last)) {  // past the table: s < exp(-3 alpha_s), exact but slow (never in a rollout)
    forcing_exact(u, out);
    return;
  }
  const auto k = static_cast<std::size_t>(x > 0 ? x : 0);
  const double t = x - static_cast<double>(k), t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
               h11 = t3 - t2;
  constexpr double h = 1.0 / kNodesPerUnit;
  const auto& a = table_[k];
  const auto& b = table_[k + 1];
  for (std::size_t c = 0; c < static_cast<std::size_t>(Channels); ++c)
    out[c] = h00 * a[c] + h10 * h * a[kForcingChannels + c] + h01 * b[c] +
             h11 * h * b[kForcingChannels + c];
}

}  // namespace mimic
