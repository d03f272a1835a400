#pragma once
// Conditioning the distribution on via-points (docs/promp.md, "Via-points"; Paraschos et al. 2013,
// eq. 5): the most likely parameters given that the trajectory passes through each point within its
// sigma,
//   theta' = mu + Sigma H^T (H Sigma H^T + diag(sigma^2))^-1 (y - H mu),
// H the rows of the position's linear map at the points' phases (learn/promp/response_table.hpp).
// A request that names a start or goal is carried there by the spatial scaling, as a plain one is
// (learn/dmp/spatial_scaling.hpp): the points are taken back into the mean's frame by the same map,
// and the mean's start, goal and position at u = 1 are held at the mean's own, so a point on the
// plain path leaves it unchanged. A request naming neither lets the start and goal move as much as
// the demonstrations' did. sigma = 0
// is exact (the covariance's ridge makes H Sigma H^T invertible). With fewer demonstrations than
// the observed coordinates plus one, the ridge (in proportion to each parameter's own variance)
// shapes what the demonstrations do not.
#include <optional>
#include <span>
#include <vector>

#include "learn/dmp/rollout.hpp"
#include "learn/promp/promp.hpp"

namespace mimic {

struct ViaPoint {
  double t = 0;  // seconds from the movement's start, in (0, duration]
  Vec3 position = Vec3::Zero();
  double sigma = 0;  // metres, >= 0
};

// Throws InputError naming "via" (a time outside the movement, a non-finite value or one beyond
// 10 m, a negative sigma).
Skill condition_on(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request);

// The conditioned distribution whole: its mean (condition_on's skill) and its covariance, the
// posterior's (Paraschos 2013, eq. 5)
//   Sigma' = Sigma - Sigma H^T (H Sigma H^T + diag(sigma^2))^-1 H Sigma,
// which is what the band served with via-points is (learn/promp/served_spread.hpp): near zero at an
// exact point and at a named start and goal, growing away from them, never wider than Sigma's.
struct ConditionedDistribution {
  Skill mean;
  Eigen::MatrixXd covariance;  // over theta, as WeightDistribution::covariance()
  // The distribution mean's grip neighbourhoods (learn/dmp/grip_approach.hpp), where its skill
  // turns its path near the grips: the points were taken back by the mean's turn about them.
  std::optional<std::vector<GripNeighbourhood>> mean_grips;
};
// `mean_model`: promp.mean compiled, where the caller has it (a server keeps it); else compiled here.
ConditionedDistribution condition_distribution(const Promp& promp, std::span<const ViaPoint> points,
                                               const RolloutRequest& request, const SkillModel* mean_model = nullptr);

// The conditioned mean compiled for rollouts: near the grips its path turns about the mean's grip
// points, so a point on the served path is passed as exactly as on the plain one. (Compiled alone
// it would turn about its own, which a point near a grip moves.)
SkillModel compiled_mean(ConditionedDistribution conditioned);
// condition_on's skill so compiled (what a server serves for via-points).
SkillModel conditioned_model(const Promp& promp, std::span<const ViaPoint> points, const RolloutRequest& request,
                             const SkillModel* mean_model = nullptr);

}  // namespace mimic
