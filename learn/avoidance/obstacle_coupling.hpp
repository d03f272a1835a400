#pragma once
// The coupling term that steers a DMP around obstacles (docs/dmp.md#coupling-terms): the
// gradient of Park et al.'s (2008) dynamic potential
//   U = lambda (cos theta)^beta |v| / p   while approaching (cos theta = -v.n / |v| > 0), else 0,
// with p the gripper's distance to the obstacle's margin (core/obstacles/gripper_shape.hpp,
// core/obstacles/obstacle_distance.hpp) and n the direction that distance grows in. It pushes back along n
// and turns the sideways part of the velocity further sideways (the nearest point taken as a
// point obstacle; the turning applied across the velocity only, so it steers and never speeds
// the movement up), is zero at rest (the goal stays the DMP's attractor) and moving away, and is
// bounded: the sum over obstacles never exceeds what the DMP's spring pulls from kMaxPull away.
// Smooth: the potential tapers to zero over the outer kTaper of its influence, and the term the
// rollout gets is the potential's gradient low-passed in phase time (kSmoothing): the nearest
// part of the gripper, and so the direction n, can change at once (the hand, a finger, the held
// sponge take turns), and a step in the term is a step in the path's acceleration, which a
// torque-controlled arm answers with a torque step its rate limit forbids
// (docs/dmp.md#coupling-terms).
#include <vector>

#include "core/obstacles/gripper_shape.hpp"
#include "core/obstacles/obstacle.hpp"
#include "learn/dmp/coupling.hpp"

namespace mimic::avoidance {

struct CouplingGains {
  double lambda = 0.03;  // m^2 per unit phase: the potential's strength
  double beta = 2;       // how narrow the cone of approach it acts in
  // Metres: p is held at least this (the margin surface itself gives a finite, bounded push).
  static constexpr double kMinDistance = 0.02;
  // Metres: beyond this from the margin an obstacle adds nothing (a 1/p^2 push would be < 1e-3 of
  // its value at kMinDistance).
  static constexpr double kInfluence = 0.15;
  // Metres: the potential fades to zero (a smoothstep) over this much before kInfluence.
  static constexpr double kTaper = 0.05;
  // Unit phase: the time constant of the first-order filter on the term (2 % of the movement;
  // 80 ms at the example skill's 4 s), so the coupled acceleration is continuous and its rate
  // bounded by the term's size over this.
  static constexpr double kSmoothing = 0.02;
  // Metres: the term's bound, as the spring's pull K x from this far (docs/dmp.md#coupling-terms).
  static constexpr double kMaxPull = 0.5;
};

class ObstacleCoupling final : public Coupling {
 public:
  // `stiffness`: the skill's K (the bound's scale). The obstacles and shape must outlive it.
  ObstacleCoupling(const std::vector<Obstacle>& obstacles, const GripperShape& shape, double stiffness,
                   CouplingGains gains = {});
  // The filtered term: each call advances the filter from the last call's phase (a rollout calls
  // once per sub-step, in order); a call at a phase not after the last starts it afresh at the
  // unfiltered term (a new rollout, or a single evaluation). The filter is state behind a const
  // face (Coupling's): one instance serves one rollout at a time, never two threads at once.
  Vec3 term(const CouplingState& state) const override;
  // The unfiltered term at one state: -grad U, tapered and bounded.
  Vec3 potential_term(const CouplingState& state) const;
  void append_key(std::string& key) const override;

 private:
  const std::vector<Obstacle>* obstacles_;
  const GripperShape* shape_;
  CouplingGains gains_;
  double bound_, reach_;
  mutable std::vector<OrientedBox> scratch_;
  mutable Vec3 filtered_ = Vec3::Zero(), last_raw_ = Vec3::Zero();
  mutable double last_phase_ = 0;
  mutable bool started_ = false;
};

}  // namespace mimic::avoidance
