#pragma once
// Fitting a Skill's DMPs to a Demonstration (no filtering here: see learn/features/demonstration_from.hpp).
//
// Position, per axis, the forcing target from the demo's x, x', x'' (five-point differences):
//   original: F = tau^2 x'' - K (g - x) + D tau x', regressed on s (g - x0) (the paper's LWR
//             regressor, docs/paper-fidelity.md: F is *not* also divided by (g - x0));
//   modified: f = (tau^2 x'' + D tau x') / K - (g - x) + (g - x0) s, regressed on s;
//   scaled:   F = tau^2 x'' - K (g - x) + D tau x' as a vector, regressed on s alone (the rollout
//             rotates and scales it: learn/dmp/spatial_scaling.hpp).
// Orientation (quaternion DMP, Ude 2014): F = tau^2 w' - K 2 log(g q*) + D tau w, regressed on s.
// Regression: batch ridge least squares on the normalized bases, or the paper's LWR per basis.
#include "core/demonstration.hpp"
#include "core/skill.hpp"

namespace mimic {

// Throws InputError for a demonstration that cannot be learned with these params.
Skill fit_skill(const Demonstration& demo, const LearnParams& params);

// Checks a demonstration on its own: sizes, finite values, strictly increasing time.
void validate_demonstration(const Demonstration& demo);

}  // namespace mimic
