// The band served with via-points is the conditioned distribution's (docs/promp.md, "Via-points"):
// Sigma' = Sigma - Sigma H^T (H Sigma H^T + Sigma_y)^-1 H Sigma, through the position's linear map.
#include <gtest/gtest.h>

#include <algorithm>

#include "learn/promp/served_spread.hpp"
#include "learn/promp/via_points.hpp"
#include "promp_test_support.hpp"

using namespace mimic;
using namespace mimic::testing;

namespace {

const Promp& five() {
  static const Promp p = learn_promp(synth::five_demo_task().demonstrations(), LearnParams{});
  return p;
}

RolloutRequest at_1ms() {
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  return r;
}

std::vector<double> widths(const std::vector<SampleSpread>& band) {
  std::vector<double> out;
  for (const SampleSpread& s : band) out.push_back(s.position_std.norm());
  return out;
}

}  // namespace

// Five demonstrations vary in four directions of theta (rank N - 1); a request that names no start
// or goal observes only the point's three coordinates, which leaves one: the band closes at the
// point and opens away from it.
TEST(PrompConditionedSpread, IsZeroAtAnExactViaPointGrowsAwayAndStaysInsideTheUnconditionedBand) {
  const Promp& p = five();
  const RolloutRequest r = at_1ms();
  const double t = 0.4 * p.mean.tau;
  const Vec3 y = position_at(mean_rollout(with_parameters(p.mean, p.weights.samples[0])), t);
  const ViaPoint via{t, y, 0};
  const ConditionedDistribution given = condition_distribution(p, std::span(&via, 1), r);
  // Its mean is condition_on's skill.
  EXPECT_LT((parameters_of(given.mean) - parameters_of(condition_on(p, std::span(&via, 1), r))).norm(), 1e-9);
  const Trajectory traj = rollout(SkillModel(given.mean), r);
  const std::vector<double> band = widths(served_spread(p, given, r, traj));
  const auto prior_spread = served_spread(p, r, mean_rollout(p.mean));
  const std::vector<double> prior = widths(prior_spread);
  ASSERT_EQ(band.size(), traj.size());
  const auto k = static_cast<std::size_t>(std::lround(t / r.dt));
  ASSERT_GT(prior[k], 0.01);  // the demonstrations differ there by centimetres
  EXPECT_LT(band[k], 1e-3 * prior[k]) << band[k];
  // Away from the point it opens, steadily over the 0.3 s either side (then as the one direction
  // left varies along the path), and at the start it is a share of the demonstrations' spread again.
  for (std::size_t d = 100; d <= 300; d += 100) {
    EXPECT_GT(band[k - d], band[k - d + 100]) << "at " << d << " ms before";
    EXPECT_GT(band[k + d], band[k + d - 100]) << "at " << d << " ms after";
  }
  for (const std::size_t i : {k - 300, k + 300}) {
    EXPECT_GT(band[i], 30 * band[k]) << i;
    EXPECT_GT(band[i], 0.02 * prior[i]) << i;
  }
  EXPECT_GT(band.front(), 0.3 * prior.front());
  // Never wider than the unconditioned band (a posterior's variance is at most the prior's), per axis.
  const auto conditioned = served_spread(p, given, r, traj);
  for (std::size_t i = 0; i < std::min(conditioned.size(), prior_spread.size()); ++i)
    for (int a = 0; a < 3; ++a)
      EXPECT_LE(conditioned[i].position_std[a], prior_spread[i].position_std[a] + 1e-6) << "t=" << traj.samples[i].t << " axis " << a;
  // The orientation is not conditioned: its spread is the demonstrations'.
  EXPECT_LT((conditioned[k].orientation_std - prior_spread[k].orientation_std).norm(), 1e-12);
}

TEST(PrompConditionedSpread, ALooseViaPointNarrowsTheBandWithoutClosingIt) {
  const Promp& p = five();
  const RolloutRequest r = at_1ms();
  const double t = 0.5 * p.mean.tau;
  const auto k = static_cast<std::size_t>(std::lround(t / r.dt));
  const std::vector<double> prior = widths(served_spread(p, r, mean_rollout(p.mean)));
  const ViaPoint via{t, position_at(mean_rollout(p.mean), t), prior[k]};
  const ConditionedDistribution given = condition_distribution(p, std::span(&via, 1), r);
  const double at = widths(served_spread(p, given, r, rollout(SkillModel(given.mean), r)))[k];
  EXPECT_GT(at, 0.2 * prior[k]);
  EXPECT_LT(at, 0.9 * prior[k]);
}

TEST(PrompConditionedSpread, ANamedStartAndGoalAreObservedToo) {
  // As a trajectory route always names them: 9 more coordinates observed. With five demonstrations
  // (four directions of variation) these and a point leave none: the band is the ridge's at most,
  // a thousandth of the prior's, closed at the point and at the start.
  const Promp& p = five();
  RolloutRequest r = at_1ms();
  r.start = p.mean.start;
  r.goal = p.mean.goal;
  const ViaPoint via{0.5 * p.mean.tau, position_at(mean_rollout(p.mean), 0.5 * p.mean.tau) + Vec3(0, 0.01, 0), 0};
  const ConditionedDistribution given = condition_distribution(p, std::span(&via, 1), r);
  const std::vector<double> band = widths(served_spread(p, given, r, rollout(SkillModel(given.mean), r)));
  const std::vector<double> prior = widths(served_spread(p, r, rollout(SkillModel(p.mean), r)));
  const auto k = static_cast<std::size_t>(std::lround(via.t / r.dt));
  EXPECT_LT(band.front(), 1e-3 * prior.front());
  EXPECT_LT(band[k], 1e-3 * prior[k]);
  // Elsewhere the ridge's share: in each parameter's own units, so of the band's size at its widest.
  EXPECT_LT(*std::max_element(band.begin(), band.end()), 2e-3 * *std::max_element(prior.begin(), prior.end()));
}
