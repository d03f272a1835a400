#pragma once
// A detour: a smooth, compactly supported deformation added to a rollout where its local
// steering (learn/avoidance/obstacle_coupling.hpp) cannot clear an obstacle, such as a cup below
// the carry that the held object hangs into (docs/dmp.md#detours, docs/obstacles.md#detours).
//   x'(u) = x(u) + w(u) offset,   u = t / tau (phase time)
// with w the plateau over [begin, full, held, end] (learn/dmp/plateau.hpp): outside [begin, end]
// the rollout is untouched, the path's velocity, acceleration and jerk stay continuous
// (docs/dmp.md#coupling-terms), and a rollout made slower by a factor gets the same path.
#include <vector>

#include "core/trajectory.hpp"
#include "learn/dmp/plateau.hpp"

namespace mimic::avoidance {

struct Detour {
  // Phase times (t / tau), begin <= full <= held <= end.
  double begin = 0, full = 0, held = 0, end = 0;
  Vec3 offset = Vec3::Zero();  // m: the displacement over [full, held]
  std::size_t obstacle = 0;    // the index of the obstacle it clears (what replies name)

  // Every member, exactly: planning asks whether a search found the same detours again.
  bool operator==(const Detour&) const = default;
};

// w and its first two derivatives in phase time at u.
using DetourWeight = PlateauWeight;
DetourWeight detour_weight(const Detour& d, double u);

// Adds the detours to `t`'s positions, velocities and accelerations; `tau` s: the rollout's
// duration (its phase time is t / tau). Samples outside every detour's support are unchanged.
void apply_detours(Trajectory& t, const std::vector<Detour>& detours, double tau);

}  // namespace mimic::avoidance
