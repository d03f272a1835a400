// Several demonstrations, one skill (issue 36's Done-when at the method level, on synthesized sets
// with known variation: learn/synth/varied_task.hpp).
#include <gtest/gtest.h>

#include <numeric>

#include "core/error.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/promp/outliers.hpp"
#include "learn/promp/promp_json.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/served_spread.hpp"
#include "learn/promp/via_points.hpp"
#include "promp_test_support.hpp"

using namespace mimic;
using namespace mimic::testing;

namespace {

std::vector<std::size_t> first(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

const Promp& five() {
  static const Promp p = learn_promp(synth::five_demo_task().demonstrations(), LearnParams{});
  return p;
}

}  // namespace

TEST(Promp, MeanIsWithin2mmRmsOfTheTrueMeanPath) {
  const synth::VariedTask task = synth::five_demo_task();
  const double rms = rms_to_true_mean(five().mean, true_mean_path(task, first(5)));
  EXPECT_LT(rms, 0.002) << "RMS " << rms * 1000 << " mm";
  // The true mean's duration: the mean of the demonstrations'.
  EXPECT_NEAR(five().mean.tau, 4.0, 1e-9);
}

TEST(Promp, ServedStdIsWithin20PercentOfTheSampleStd) {
  const synth::VariedTask task = synth::five_demo_task();
  const auto truth = true_mean_path(task, first(5));
  const SkillModel model(five().mean);
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  const Trajectory traj = rollout(model, r);
  const auto spread = served_spread(five(), r, traj);
  ASSERT_EQ(spread.size(), traj.size());
  int checked = 0;
  for (const TruePoint& p : truth) {
    if (p.std.norm() < 0.003) continue;  // where the demonstrations meet (the goal) a ratio says nothing
    const auto k = std::min(static_cast<std::size_t>(std::lround(p.t / r.dt)), traj.size() - 1);
    const double served = spread[k].position_std.norm(), sample = p.std.norm();
    EXPECT_NEAR(served, sample, 0.2 * sample) << "at t=" << p.t;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(Promp, GraspTimesAreWithinOneFrameOfTheTrueMedian) {
  const synth::VariedTask task = synth::five_demo_task();
  const Promp& p = five();
  ASSERT_EQ(p.grasp.changes.size(), 2u);
  EXPECT_EQ(p.grasp.initial, 0);
  for (std::size_t c = 0; c < 2; ++c) {
    const double u = c == 0 ? task.close_u : task.release_u;
    std::vector<double> t;
    for (std::size_t i = 0; i < 5; ++i) t.push_back(task.time_at(i, u));
    double mean = 0;
    for (double x : t) mean += x / 5;  // on the common clock every one is at the mean time of u
    EXPECT_NEAR(p.grasp.changes[c].t, mean, 1 / task.fps) << "change " << c;
    EXPECT_EQ(p.grasp.changes[c].value, c == 0 ? 1 : 0);
    EXPECT_LT(p.grasp.changes[c].spread, 2 / task.fps);  // each demo's change is known to half a frame
  }
  // Served: the mean skill closes and opens there.
  const Trajectory traj = mean_rollout(p.mean);
  double closed_at = -1, opened_at = -1;
  for (std::size_t k = 1; k < traj.size(); ++k) {
    if (traj.samples[k].gripper > 0.5 && traj.samples[k - 1].gripper < 0.5) closed_at = traj.samples[k].t;
    if (traj.samples[k].gripper < 0.5 && traj.samples[k - 1].gripper > 0.5) opened_at = traj.samples[k].t;
  }
  EXPECT_NEAR(closed_at, p.grasp.changes[0].t, 2e-3);
  EXPECT_NEAR(opened_at, p.grasp.changes[1].t, 2e-3);
}

TEST(Promp, GraspMedianIsTheMedianOfDifferingTimes) {
  // Three demonstrations of one path closing at different phases: the median wins, not the mean.
  synth::VariedTask task;
  task.variations = {{}, {}, {}};
  std::vector<Demonstration> demos;
  const double close[] = {0.3, 0.35, 0.5};
  for (std::size_t i = 0; i < 3; ++i) {
    task.close_u = close[i];
    demos.push_back(task.demonstration(i));
  }
  const Promp p = learn_promp(demos, LearnParams{});
  ASSERT_EQ(p.grasp.changes.size(), 2u);
  EXPECT_NEAR(p.grasp.changes[0].t, 0.35 * 4, 1 / task.fps);
  EXPECT_GT(p.grasp.changes[0].spread, 0.2);
}

TEST(Promp, ViaPointIsMetWithin1mmAtSigmaZeroAndStaysInsideThreeSigma) {
  // A point the distribution holds likely: where the first demonstration, aligned and fit, is at 40 %
  // of the movement (one of five samples lies within (N - 1) / sqrt(N) = 1.8 standard deviations of
  // their mean in Mahalanobis distance, so the conditioned path stays within 1.8 sigma everywhere).
  const Promp& p = five();
  const Trajectory prior = mean_rollout(p.mean);
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  const auto spread = served_spread(p, r, prior);
  const double t = 0.4 * p.mean.tau;
  const Vec3 y = position_at(mean_rollout(with_parameters(p.mean, p.weights.samples[0])), t);
  const auto k = static_cast<std::size_t>(std::lround(t / r.dt));
  ASSERT_GT((prior.samples[k].position - y).norm(), 0.01);  // the point is not on the mean
  const ViaPoint via{t, y, 0};
  const Skill conditioned = condition_on(p, std::span(&via, 1), r);
  const Trajectory traj = rollout(SkillModel(conditioned), r);
  EXPECT_LT((position_at(traj, t) - y).norm(), 0.001);
  for (std::size_t i = 0; i < std::min(traj.size(), prior.size()); ++i)
    for (int a = 0; a < 3; ++a)
      EXPECT_LE(std::abs(traj.samples[i].position[a] - prior.samples[i].position[a]),
                3 * spread[i].position_std[a] + 1e-4)
          << "t=" << traj.samples[i].t << " axis " << a;
  // With a sigma the trajectory passes nearer than the prior but not through.
  const ViaPoint loose{t, y, 0.5 * spread[k].position_std.norm()};
  const Trajectory soft = rollout(SkillModel(condition_on(p, std::span(&loose, 1), r)), r);
  const double miss = (position_at(soft, t) - y).norm();
  EXPECT_GT(miss, 0.001);
  EXPECT_LT(miss, 0.8 * (prior.samples[k].position - y).norm());
}

TEST(Promp, ViaPointFollowsTheRequestsStartAndGoal) {
  const Promp& p = five();
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  r.start = p.mean.start + Vec3(0.05, 0.02, 0);
  r.goal = p.mean.goal + Vec3(-0.03, 0.04, 0.02);
  const ViaPoint via{2.0, Vec3(0.5, 0.05, 0.3), 0};
  const Trajectory traj = rollout(SkillModel(condition_on(p, std::span(&via, 1), r)), r);
  EXPECT_LT((position_at(traj, 2.0) - via.position).norm(), 0.001);
  EXPECT_LT((traj.samples.front().position - *r.start).norm(), 1e-9);
  EXPECT_LT((traj.samples.back().position - *r.goal).norm(), 0.005);
}

// A new start and goal far from the demonstrations' (the plain path turned, scaled and shifted
// by the spatial scaling): a via-point on that plain path leaves it unchanged, and one a served
// standard deviation beside it passes it and bends the path little elsewhere. The
// via-points are carried into the mean's frame by the same map as the plain path
// (learn/promp/via_points.hpp); held as exact observations of a start and goal the demonstrations
// never came near, they had bent the path by tens of centimetres. Near the grips the served path
// turns as the hand does (learn/dmp/grip_approach.hpp): a point is turned back by the mean's turn,
// and the conditioned skill turns about the mean's grip points (conditioned_model).
TEST(Promp, ViaPointOnThePlainPathOfANewStartAndGoalLeavesItAndOneBesideItBendsItLittle) {
  const Promp& p = five();
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  r.start = Vec3(0.45, -0.25, 0.25);
  r.goal = Vec3(0.55, 0.2, 0.15);
  ASSERT_GT((*r.start - p.mean.start).norm(), 0.1);
  const Trajectory plain = rollout(SkillModel(p.mean), r);
  const auto spread = served_spread(p, r, plain);
  for (double share : {0.3, 0.5, 0.7}) {
    const double t = share * p.mean.tau;
    const auto k = static_cast<std::size_t>(std::lround(t / r.dt));
    const ViaPoint on{t, plain.samples[k].position, 0};
    const Trajectory same = rollout(conditioned_model(p, std::span(&on, 1), r), r);
    ASSERT_EQ(same.size(), plain.size());
    double worst = 0;
    for (std::size_t i = 0; i < plain.size(); ++i)
      worst = std::max(worst, (same.samples[i].position - plain.samples[i].position).norm());
    EXPECT_LT(worst, 1e-4) << "at " << share;

    int axis = 0;
    spread[k].position_std.maxCoeff(&axis);
    Vec3 beside = plain.samples[k].position;
    beside[axis] += spread[k].position_std[axis];
    const ViaPoint off{t, beside, 0};
    const Trajectory bent = rollout(conditioned_model(p, std::span(&off, 1), r), r);
    EXPECT_LT((position_at(bent, t) - beside).norm(), 0.001) << "at " << share;
    EXPECT_LT((bent.samples.front().position - *r.start).norm(), 1e-9);
    EXPECT_LT((bent.samples.back().position - *r.goal).norm(), (plain.samples.back().position - *r.goal).norm() + 1e-4);
    // Within three served standard deviations of the plain path, and where the demonstrations
    // barely vary (at the goal they agree within 0.1 mm), within a tenth of the point's offset:
    // what the ridge shapes where they say nothing (docs/promp.md).
    for (std::size_t i = 0; i < std::min(bent.size(), plain.size()); ++i)
      ASSERT_LE((bent.samples[i].position - plain.samples[i].position).norm(),
                3 * spread[i].position_std.norm() + 0.1 * spread[k].position_std[axis])
          << "at " << share << ", t=" << bent.samples[i].t;
  }
}

TEST(Promp, ViaPointOutsideTheMovementIsRefusedNamingVia) {
  const RolloutRequest r;
  for (const ViaPoint& v : {ViaPoint{0, Vec3(0.4, 0, 0.3), 0}, ViaPoint{9, Vec3(0.4, 0, 0.3), 0},
                           ViaPoint{1, Vec3(0.4, 0, 0.3), -1}, ViaPoint{1, Vec3(NAN, 0, 0.3), 0}}) {
    try {
      condition_on(five(), std::span(&v, 1), r);
      ADD_FAILURE() << "accepted t=" << v.t << " sigma=" << v.sigma;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "via");
    }
  }
}

TEST(Promp, CorruptedSixthIsFlaggedAndExcludingItRestoresTheMean) {
  const synth::VariedTask task = synth::five_demo_task(true);
  const auto demos = task.demonstrations();
  const Promp all = learn_promp(demos, LearnParams{});
  ASSERT_EQ(all.quality.per_demo.size(), 6u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_FALSE(all.quality.per_demo[i].outlier) << i;
  EXPECT_TRUE(all.quality.per_demo[5].outlier);
  EXPECT_GT(all.quality.per_demo[5].outlier_distance, kOutlierSpreads);
  const auto truth = true_mean_path(task, first(5));
  EXPECT_GT(rms_to_true_mean(all.mean, truth), 0.002);  // the corrupted demo pulls the mean away

  PrompOptions o;
  o.exclude_outliers = true;
  const Promp kept = learn_promp(demos, LearnParams{}, o);
  EXPECT_EQ(kept.used, first(5));
  EXPECT_EQ(kept.quality.demos, 6u);
  EXPECT_EQ(kept.quality.used, 5u);
  EXPECT_FALSE(kept.quality.per_demo[5].used);
  EXPECT_TRUE(kept.quality.per_demo[5].outlier);
  const double rms = rms_to_true_mean(kept.mean, truth);
  EXPECT_LT(rms, 0.002) << "RMS " << rms * 1000 << " mm";
}

TEST(Promp, InliersScoreNearTheirExpectedDistance) {
  // Like the others: about sqrt(1 + 1/(N-1)) ~ 1.1 of the others' spreads, well under the cut.
  for (const DemoQuality& q : five().quality.per_demo) {
    EXPECT_GT(q.outlier_distance, 0.3);
    EXPECT_LT(q.outlier_distance, 2.5);
  }
}

TEST(Promp, QualityReportNamesDemosCostSpreadAndLeaveOneOut) {
  const PrompQuality& q = five().quality;
  EXPECT_EQ(q.demos, 5u);
  EXPECT_EQ(q.used, 5u);
  EXPECT_EQ(q.reference, 2u);  // the median duration, 4.0 s
  EXPECT_GT(q.alignment_cost, 0);
  EXPECT_LT(q.alignment_cost, 0.03);
  EXPECT_EQ(q.per_demo[q.reference].alignment_cost, 0);
  // Spread: the starts differ by 2 cm, mid-path by 2 cm sideways, the goal is shared.
  EXPECT_GT(q.start.position, 0.01);
  EXPECT_GT(q.middle.position, 0.01);
  EXPECT_LT(q.end.position, 0.002);
  // Leave-one-out: the others' mean sent to a demonstration's start and goal misses its own
  // deviation (up to 2 cm at mid-path, its RMS over the movement well under that).
  EXPECT_GT(q.loo_rmse, 0.002);
  EXPECT_LT(q.loo_max, 0.02);
  EXPECT_LE(q.loo_rmse, q.loo_max);
}

TEST(Promp, MeanSkillGeneralizesToANewStartAndGoalAsOneDemoSkillsDo) {
  const Promp& p = five();
  RolloutRequest r;
  r.start = Vec3(0.3, -0.1, 0.25);
  r.goal = Vec3(0.5, 0.3, 0.15);
  r.dt = 0.01;
  const Trajectory traj = rollout(SkillModel(p.mean), r);
  EXPECT_LT((traj.samples.front().position - *r.start).norm(), 1e-9);
  EXPECT_TRUE(traj.reached_goal);
  // The band turns and scales with the movement: its size at mid-path scales by |g - x0| ratio.
  const auto spread = served_spread(p, r, traj);
  const double ratio = (*r.goal - *r.start).norm() / (p.mean.goal - p.mean.start).norm();
  const auto mid = traj.size() / 2;
  const SpreadAt own = spread_at(p, traj.samples[mid].t / p.mean.tau);
  EXPECT_NEAR(spread[mid].position_std.norm(), ratio * own.position, 0.15 * ratio * own.position);
}

TEST(Promp, OneFormulationOnlyAndAtLeastTwoDemos) {
  LearnParams original;
  original.formulation = Formulation::original;
  const auto demos = synth::five_demo_task().demonstrations();
  try {
    learn_promp(demos, original);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "formulation");
  }
  try {
    learn_promp(std::span(demos).first(1), LearnParams{});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "demos");
  }
}

TEST(Promp, TheStoredDistributionServesTheSameSpreadAndViaPoints) {
  const Promp& p = five();
  const Promp back = promp_from_json(Json::parse(distribution_json(p).dump()), p.mean);
  RolloutRequest r;
  r.start = Vec3(0.3, -0.2, 0.3);
  r.goal = Vec3(0.5, 0.3, 0.1);
  const Trajectory traj = rollout(SkillModel(p.mean), r);
  const auto a = served_spread(p, r, traj), b = served_spread(back, r, traj);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR((a[i].position_std - b[i].position_std).norm(), 0, 1e-12);
    EXPECT_NEAR((a[i].orientation_std - b[i].orientation_std).norm(), 0, 1e-12);
  }
  const ViaPoint via{2.0, Vec3(0.45, 0.05, 0.3), 0.001};
  EXPECT_NEAR((parameters_of(condition_on(p, std::span(&via, 1), r)) - parameters_of(condition_on(back, std::span(&via, 1), r))).norm(),
              0, 1e-9);
  EXPECT_THROW(promp_from_json(Json::parse(R"({"samples":[[1,2]]})"), p.mean), InputError);
}
