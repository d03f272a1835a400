// The scaled formulation (the default): arrives at tau, keeps the demo's shape under a rotation
// and scale of its start->goal vector, and stays bounded where that vector says nothing (a loop).
#include <gtest/gtest.h>

#include <random>

#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/dmp/spatial_scaling.hpp"
#include "tests/support/generalization.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

namespace {
LearnParams defaults_with(Formulation f) {
  LearnParams p;
  p.formulation = f;
  return p;
}
// The scaled form's own path, which these tests hold to the demo's shape: with grip_approach=hand
// (the default) the path near the grips turns with the hand instead (grip_approach_test.cpp).
LearnParams plain_path() {
  LearnParams p;
  p.grip_approach = GripApproach::path;
  return p;
}
}  // namespace

TEST(SpatialScaling, DefaultFormulationIsScaled) { EXPECT_EQ(LearnParams{}.formulation, Formulation::scaled); }

TEST(SpatialScaling, RotationOntoMapsDirectionsIncludingOpposite) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 200; ++i) {
    const Vec3 a(n(rng), n(rng), n(rng)), b(n(rng), n(rng), n(rng));
    const Mat3 r = rotation_onto(a, b);
    EXPECT_NEAR((r * a.normalized() - b.normalized()).norm(), 0, 1e-9);
    EXPECT_NEAR((r.transpose() * r - Mat3::Identity()).norm(), 0, 1e-9);
    EXPECT_NEAR(r.determinant(), 1, 1e-9);
    const Mat3 back = rotation_onto(a, -a);
    EXPECT_NEAR((back * a + a).norm(), 0, 1e-9);
    // No roll: the horizontal across a's direction maps onto the horizontal across b's.
    const Vec3 across = Vec3::UnitZ().cross(a).normalized();
    EXPECT_NEAR((r * across).z(), 0, 1e-9);
    EXPECT_NEAR((r * across - Vec3::UnitZ().cross(b).normalized()).norm(), 0, 1e-9);
  }
  // Sent back the way it came, a horizontal demo keeps its up: a half turn about z; and so it
  // does a millimetre off opposite (where the smallest rotation turns it upside down).
  const Mat3 half = rotation_onto(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  EXPECT_NEAR((half * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 0, 1e-12);
  const Mat3 near_half = rotation_onto(Vec3(0.3, 0, 0), Vec3(-0.3, 0, 0.001));
  EXPECT_GT((near_half * Vec3::UnitZ()).z(), 0.99);
  EXPECT_NEAR((rotation_onto(Vec3(0, 0, 1), Vec3(1, 0, 0)) * Vec3(0, 0, 1) - Vec3(1, 0, 0)).norm(), 0, 1e-12);
}

TEST(SpatialScaling, ShortGoalVectorFallsBackToTranslation) {
  const SpatialScaling long_one = spatial_scaling(Vec3(0.3, 0, 0), 0.35, Vec3(0, 0.6, 0));
  EXPECT_NEAR((long_one.transform * Vec3(0.3, 0, 0) - Vec3(0, 0.6, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(long_one.residual.norm(), 0, 1e-12);
  const SpatialScaling loop = spatial_scaling(Vec3(0.005, 0, 0), 0.12, Vec3(0.001, 0, 0));
  EXPECT_EQ(loop.transform, Mat3::Identity());
  EXPECT_NEAR((loop.residual - Vec3(-0.004, 0, 0)).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(blend_drive(1.0, 156.25, 25), 0);
  EXPECT_DOUBLE_EQ(blend_drive(0.0, 156.25, 25), -156.25);
}

TEST(SpatialScaling, DefaultsArriveOnTimeForTheBenchmarkShift) {
  // Targets: reproduction <= 0.2 mm RMS against the demo as given; start +(0.10, -0.05, 0.02),
  // goal +(-0.05, 0.10, 0): goal error at tau <= 0.5 mm, a default rollout <= 1.1 tau (here it
  // stops at tau: settling, cut at 1.1 tau anyway, is not needed).
  const Demonstration demo = fixtures::smooth_demo();
  const Skill s = learn_skill(demo, LearnParams{});
  EXPECT_LE(s.quality.reproduction_rmse, 0.2e-3);
  const auto g = fixtures::generalize(SkillModel(s), demo, s.start + Vec3(0.1, -0.05, 0.02),
                                      s.goal + Vec3(-0.05, 0.1, 0));
  EXPECT_LE(g.goal_error_at_tau, 0.5e-3);
  EXPECT_LE(g.duration_over_tau, 1.0 + 1e-9);  // stopped at tau: within tolerance on time
  EXPECT_LE(g.goal_distance, 1e-3);
}

TEST(SpatialScaling, RandomGoalsArriveOnTimeWithTheShapeRotatedAndScaled) {
  const Demonstration demo = fixtures::smooth_demo();
  const Skill s = learn_skill(demo, plain_path());
  const SkillModel m(s);
  const Vec3 a = s.goal - s.start;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int i = 0; i < 20; ++i) {
    const Vec3 start = s.start + Vec3(u(rng), u(rng), 0.2 * u(rng));
    const Vec3 b(u(rng), u(rng), 0.5 * u(rng));
    if (b.norm() < 0.05) continue;
    const SpatialScaling sc = spatial_scaling(a, s.extent, b);
    const auto g = fixtures::generalize(m, demo, start, start + b, sc.transform.inverse());
    const double scale = b.norm() / a.norm();
    EXPECT_LE(g.goal_error_at_tau, 0.5e-3 * std::max(1.0, scale)) << i;
    EXPECT_LE(g.shape_error, 1e-3) << i;  // in the demo's frame and size
    EXPECT_LE(g.duration_over_tau, 1.0 + 1e-9) << i;
  }
}

TEST(SpatialScaling, MirroredGoalKeepsTheShapeTurnedAbout) {
  // The goal mirrored through the start: the demo's path turned half a turn (shape error in mm
  // against the demo; the modified form first heads the demo's way and overshoots).
  const Demonstration demo = fixtures::smooth_demo();
  const Skill s = learn_skill(demo, plain_path());
  const Vec3 a = s.goal - s.start;
  const auto g = fixtures::generalize(SkillModel(s), demo, s.start, s.start - a, rotation_onto(-a, a));
  EXPECT_LE(g.goal_error_at_tau, 0.5e-3);
  EXPECT_LE(g.shape_error, 1e-3);
  const Skill modified = learn_skill(demo, defaults_with(Formulation::modified));
  const auto gm = fixtures::generalize(SkillModel(modified), demo, s.start, s.start - a, rotation_onto(-a, a));
  EXPECT_GT(gm.shape_error, 20 * g.shape_error);
}

TEST(SpatialScaling, LoopWithGoalNextToStartKeepsTheLoop) {
  // A loop ending 5 mm from its start, asked to end 1 mm from it: its start->goal vector is no
  // direction to scale by, so the loop is kept as it is (shape error within the 4 mm the goal
  // moved plus 1 mm), no blow-up (extent within 5 % of the demo's), and it arrives on time.
  const Demonstration loop = fixtures::loop_demo();
  const Skill s = learn_skill(loop, LearnParams{});
  const Vec3 goal = s.start + Vec3(0.001, 0, 0);
  const auto g = fixtures::generalize(SkillModel(s), loop, s.start, goal);
  const double moved = (goal - s.start - (s.goal - s.start)).norm();
  EXPECT_LE(g.shape_error, moved + 1e-3);
  EXPECT_LE(g.extent, 1.05 * s.extent);
  EXPECT_GE(g.extent, 0.9 * s.extent);
  EXPECT_LE(g.goal_error_at_tau, 0.5e-3);
  EXPECT_LE(g.duration_over_tau, 1.0 + 1e-9);  // stopped at tau: within tolerance on time
}

TEST(SpatialScaling, EveryFormulationLearnsWithPositionRegression) {
  // The position fit models each form's own drive: each reproduces its demo, and the original
  // form still arrives exactly at tau for the benchmark shift (the modified form is late by
  // design).
  const Demonstration demo = fixtures::smooth_demo();
  for (Formulation f : {Formulation::original, Formulation::modified, Formulation::scaled}) {
    for (Integrator i : {Integrator::rk4, Integrator::euler}) {
      LearnParams p = defaults_with(f);
      p.integrator = i;
      const Skill s = learn_skill(demo, p);
      EXPECT_LE(s.quality.reproduction_rmse, i == Integrator::rk4 ? 0.2e-3 : 1e-3) << to_string(f) << to_string(i);
    }
  }
  const Skill original = learn_skill(demo, defaults_with(Formulation::original));
  const auto g = fixtures::generalize(SkillModel(original), demo, original.start + Vec3(0.1, -0.05, 0.02),
                                      original.goal + Vec3(-0.05, 0.1, 0));
  EXPECT_LE(g.goal_error_at_tau, 0.1e-3);
}

TEST(SpatialScaling, IrregularSampleTimesAndAGapFitAsWell) {
  // A recording's clock is not regular, and a hand lost for 0.4 s leaves a long interval: the
  // position fit steps across it in short steps (one long RK4 step would be inexact or unstable).
  Demonstration demo;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.008, 0.008);
  for (int i = 0; i <= 60; ++i) {
    if (i > 20 && i < 33) continue;  // the gap
    const double t = i == 0 || i == 60 ? i / 30.0 : i / 30.0 + jitter(rng);
    const auto pose = fixtures::smooth_demo_at(t);
    demo.t.push_back(t);
    demo.position.push_back(pose.position);
    demo.orientation.push_back(pose.orientation);
    demo.grip.push_back(pose.grip);
  }
  const Skill s = learn_skill(demo, LearnParams{});
  EXPECT_LE(s.quality.reproduction_rmse, 0.3e-3);
  EXPECT_LE(measure_reproduction(s, fixtures::smooth_demo()).reproduction_rmse, 2e-3);  // across the gap: no blow-up
}

TEST(SpatialScaling, RolloutIsTheDemoRolloutRotatedScaledAndBlended) {
  // The scaled form's claim, against the library's own rollouts: for any weights, the rollout to a
  // new start and goal is x0 + T (x_d(t) - x0_d) + r b(u), x_d the rollout to the demo's own
  // start and goal, b the minimum-jerk blend. Checked where T carries everything (r = 0) and on
  // the loop, where T = I and r carries the change of goal. (With the grips kept level, the
  // default, the path near a grip is turned back from this: tests/unit/dmp/grip_approach_test.cpp.)
  auto check = [](const Demonstration& demo, const Vec3& start, const Vec3& goal) -> double {
    const Skill s = learn_skill(demo, plain_path());
    const SkillModel m(s);
    RolloutRequest own, moved;
    own.dt = moved.dt = 1e-3;
    own.continue_past_tau = moved.continue_past_tau = false;
    moved.start = start;
    moved.goal = goal;
    const Trajectory a = rollout(m, own), b = rollout(m, moved);
    const SpatialScaling sc = spatial_scaling(s.goal - s.start, s.extent, goal - start);
    if (a.size() != b.size()) return 1;  // a different length is a failure too
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double u = a.samples[i].t / s.tau, blend = u * u * u * (10 - 15 * u + 6 * u * u);
      const Vec3 expect = start + sc.transform * (a.samples[i].position - s.start) + blend * sc.residual;
      worst = std::max(worst, (b.samples[i].position - expect).norm());
    }
    return worst;
  };
  const Demonstration demo = fixtures::smooth_demo();
  const Vec3 a0 = demo.position.front(), g0 = demo.position.back();
  EXPECT_LE(check(demo, a0 + Vec3(0.1, -0.05, 0.02), g0 + Vec3(-0.05, 0.1, 0)), 1e-7);
  EXPECT_LE(check(demo, a0, a0 - (g0 - a0)), 1e-7);
  const Demonstration loop = fixtures::loop_demo();
  EXPECT_LE(check(loop, loop.position.front() + Vec3(0.02, 0, 0), loop.position.front() + Vec3(0.021, 0.03, 0)), 1e-7);
}

TEST(SpatialScaling, WeightlessRolloutsAreTheClosedFormSolutions) {
  // With every weight zero, hand-computed solutions of each form's own law (tau = 1, K = 156.25,
  // D = 25: a double root at -12.5), from x0 = 0 to g = 1 per axis:
  //   original, scaled: y'' + 25 y' + 156.25 y = 0, y = x - g, y(0) = -1, y'(0) = 0;
  //   modified: the same plus the coupling -K (g - x0) s, s = exp(-alpha_s t): a particular
  //   solution A exp(-alpha_s t), A = -K / (alpha_s - 12.5)^2.
  const double K = 156.25, alpha = std::log(100.0);
  for (Formulation f : {Formulation::original, Formulation::modified, Formulation::scaled}) {
    Skill s;
    s.params.formulation = f;
    s.params.damping = 25;
    s.tau = 1;
    s.demo_samples = 30;
    s.start = Vec3::Zero();
    s.goal = Vec3::Ones();
    s.extent = std::sqrt(3.0);
    s.position_weights = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 30);
    s.orientation_weights = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 30);
    s.profile_u = {0, 1};
    s.profile = {Quat::Identity(), Quat::Identity()};
    const SkillModel m(s);
    RolloutRequest r;
    r.dt = 1e-3;
    r.continue_past_tau = false;
    const Trajectory t = rollout(m, r);
    const bool coupled = f == Formulation::modified;
    const double A = coupled ? -K / ((alpha - 12.5) * (alpha - 12.5)) : 0;
    const double c1 = -1 - A, c2 = 12.5 * c1 + alpha * A;
    double worst = 0;
    for (const TrajectorySample& x : t.samples) {
      const double y = (c1 + c2 * x.t) * std::exp(-12.5 * x.t) + A * std::exp(-alpha * x.t);
      worst = std::max(worst, (x.position - Vec3::Constant(1 + y)).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 1e-8) << to_string(f);
  }
}
