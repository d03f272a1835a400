#pragma once
// The standard deviation a served trajectory carries at each sample (docs/promp.md, "Spread").
//
// Position: the covariance of the mean-frame path at phase u is J(u) Sigma J(u)^T, J(u) the linear
// map from the parameters to the position (learn/promp/response_table.hpp); a request's start and
// goal send the path through x = x0' + T (X - x0) + r b(u) (learn/dmp/spatial_scaling.hpp), so the
// served covariance is T Cov T^T: the band turns and scales with the movement. It is the spread of
// the demonstrations (their starts and goals included), not of the robot's start, which the request
// fixes. Orientation: the aligned demonstrations' spread about the tool's own axes at the same phase,
// which turning the movement's start orientation leaves unchanged.
#include <vector>

#include "core/trajectory.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/response_table.hpp"
#include "learn/promp/via_points.hpp"

namespace mimic {

struct SampleSpread {
  Vec3 position_std = Vec3::Zero();     // metres, world axes
  Vec3 orientation_std = Vec3::Zero();  // radians, about the tool's axes
};

SampleSpread mean_frame_spread(const Promp& promp, const ResponseTable& table, double u);

// One per sample of `trajectory`, rolled out from promp.mean with `request` (after any time scaling:
// the phase of a sample is its t over the request's duration).
std::vector<SampleSpread> served_spread(const Promp& promp, const RolloutRequest& request, const Trajectory& trajectory);

// The same for a trajectory rolled out from `given.mean` (conditioned on via-points): the position's
// band is the posterior's, T J Sigma' J^T T^T with T now from the conditioned skill (the identity
// where the request named the start and goal it was conditioned on). The orientation is not
// conditioned (a via-point names a position): its spread is promp's.
std::vector<SampleSpread> served_spread(const Promp& promp, const ConditionedDistribution& given,
                                        const RolloutRequest& request, const Trajectory& trajectory);

}  // namespace mimic
