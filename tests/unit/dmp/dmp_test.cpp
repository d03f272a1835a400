// The DMPs: accuracy targets, formulations as intended, time semantics, orientation, gripper.
#include <gtest/gtest.h>

#include <tuple>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "learn/dmp/basis.hpp"
#include "learn/dmp/fit.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;
constexpr double kDeg = std::numbers::pi / 180;

namespace {
LearnParams params(Formulation f = Formulation::modified, Regression r = Regression::ridge) {
  LearnParams p;
  p.formulation = f;
  p.regression = r;
  return p;
}
// The benchmark shift of dmp.md: start moved by [0.1, -0.05, 0.02], goal by [-0.05, 0.1, 0].
RolloutRequest shifted(const Skill& s) {
  RolloutRequest r;
  r.start = s.start + Vec3(0.1, -0.05, 0.02);
  r.goal = s.goal + Vec3(-0.05, 0.1, 0);
  r.dt = 1e-3;
  r.continue_past_tau = false;
  return r;
}
}  // namespace

TEST(Dmp, ReproducesItsOwnDemonstrationWithinTarget) {
  // Target: reproduction RMSE <= 0.2 mm on a 2 s, 30 Hz demo with 30 bases.
  for (Formulation f : {Formulation::modified, Formulation::original}) {
    const Skill s = learn_skill(fixtures::smooth_demo(), params(f));
    EXPECT_LE(s.quality.reproduction_rmse, 0.2e-3) << to_string(f);
    EXPECT_LE(s.quality.reproduction_max, 0.5e-3) << to_string(f);
  }
}

TEST(Dmp, OriginalFormGoalErrorAtTauWithinTarget) {
  // Target: goal error at t = tau for a shifted start and goal <= 0.1 mm.
  const Skill s = learn_skill(fixtures::smooth_demo(), params(Formulation::original));
  const RolloutRequest r = shifted(s);
  const Trajectory t = rollout(SkillModel(s), r);
  ASSERT_NEAR(t.samples.back().t, s.tau, 1e-9);
  EXPECT_LE((t.samples.back().position - *r.goal).norm(), 0.1e-3);
  EXPECT_LE((t.samples.front().position - *r.start).norm(), 1e-15);
}

TEST(Dmp, OriginalFormScalesTheShapePerAxis) {
  // tau v' = K (g - x) - D v + (g - x0) f: a new start/goal is an exact per-axis affine image.
  const Skill s = learn_skill(fixtures::smooth_demo(), params(Formulation::original));
  const SkillModel m(s);
  RolloutRequest base;
  base.continue_past_tau = false;
  RolloutRequest moved = shifted(s);
  moved.dt = base.dt;
  const Trajectory a = rollout(m, base), b = rollout(m, moved);
  ASSERT_EQ(a.size(), b.size());
  const Vec3 ratio = (*moved.goal - *moved.start).cwiseQuotient(s.goal - s.start);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 expect = *moved.start + ratio.cwiseProduct(a.samples[i].position - s.start);
    EXPECT_NEAR((b.samples[i].position - expect).norm(), 0, 1e-9) << i;
  }
}

TEST(Dmp, ModifiedFormReachesTheGoalAndKeepsTheShape) {
  const Skill s = learn_skill(fixtures::smooth_demo(), params());
  RolloutRequest r = shifted(s);
  // At tau Pastor's coupling term -K (g - x0) s still acts (s(tau) = 0.01): the new goal is a few
  // millimetres away, and the rollout continues until within tolerance.
  const Trajectory at_tau = rollout(SkillModel(s), r);
  EXPECT_GT((at_tau.samples.back().position - *r.goal).norm(), 1e-3);
  r.continue_past_tau = true;
  // By default settling stops at 1.1 tau and says how far it is.
  const Trajectory bounded = rollout(SkillModel(s), r);
  EXPECT_NEAR(bounded.samples.back().t, 1.1 * s.tau, 1e-9);
  EXPECT_FALSE(bounded.reached_goal);
  EXPECT_NEAR(bounded.goal_distance, (bounded.samples.back().position - *r.goal).norm(), 1e-15);
  EXPECT_GT(bounded.goal_distance, r.goal_tolerance);
  r.max_overtime = 2;
  r.goal_tolerance = 1e-4;
  const Trajectory t = rollout(SkillModel(s), r);
  EXPECT_TRUE(t.reached_goal);
  EXPECT_LE((t.samples.back().position - *r.goal).norm(), r.goal_tolerance);
  EXPECT_GT(t.samples.back().t, s.tau);
  // The lift over the obstacle (z bump) is kept in absolute size, not scaled.
  double peak = 0;
  for (const auto& x : t.samples) peak = std::max(peak, x.position.z() - (r.start->z() + (r.goal->z() - r.start->z()) * std::min(1.0, x.t / s.tau)));
  EXPECT_GT(peak, 0.10);
}

TEST(Dmp, PrintedModifiedFormHasNoFixedPointAtTheGoal) {
  // The paper prints tau v' = K (g - x) - D v - (g - x0) x + f. With f gone (s -> 0) its rest
  // point solves K (g - x) = (g - x0) x, i.e. x* = K g / (K + g - x0), not g. The intended form,
  // tau v' = K (g - x) - D v - K (g - x0) s + K f, rests at g.
  const double K = 156.25, D = 25, x0 = 0.2, g = 0.6, tau = 1;
  auto settle = [&](auto accel) {
    double x = x0, v = 0;
    for (double t = 0; t < 20; t += 1e-3) {
      const double s = std::exp(-4.6 * t / tau);
      const double a = accel(x, v, s) / tau;
      v += 1e-3 * a;
      x += 1e-3 * v / tau;
    }
    return x;
  };
  const double printed = settle([&](double x, double v, double) { return K * (g - x) - D * v - (g - x0) * x; });
  const double intended = settle([&](double x, double v, double s) { return K * (g - x) - D * v - K * (g - x0) * s; });
  EXPECT_NEAR(printed, K * g / (K + g - x0), 1e-9);
  EXPECT_GT(std::abs(printed - g), 1e-3);
  EXPECT_NEAR(intended, g, 1e-9);
}

TEST(Dmp, ModifiedFormLearnsADemoThatEndsWhereItStarts) {
  // g == x0 on every axis: the original form cannot learn it; the modified form can.
  Demonstration d;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 30.0, u = t / 2, a = 2 * std::numbers::pi * u * u * u * (10 - 15 * u + 6 * u * u);
    d.t.push_back(t);
    d.position.emplace_back(0.4 + 0.1 * std::sin(a), 0.1 * (1 - std::cos(a)), 0.3);
    d.orientation.push_back(Quat::Identity());
    d.grip.push_back(0);
  }
  EXPECT_THROW(learn_skill(d, params(Formulation::original)), InputError);
  const Skill s = learn_skill(d, params());
  EXPECT_LE(s.quality.reproduction_rmse, 0.5e-3);
}

TEST(Dmp, LwrIsThePapersRegressionAndLessAccurateThanRidge) {
  const Skill lwr = learn_skill(fixtures::smooth_demo(), params(Formulation::modified, Regression::lwr));
  const Skill ridge = learn_skill(fixtures::smooth_demo(), params());
  EXPECT_LE(lwr.quality.reproduction_rmse, 3e-3);
  EXPECT_GT(lwr.quality.reproduction_rmse, ridge.quality.reproduction_rmse);
  // LWR with the consistent regressor also reproduces the original form (the printed one, dividing
  // the target by (g - x0) *and* regressing on s (g - x0), would not).
  const Skill lwr_orig = learn_skill(fixtures::smooth_demo(), params(Formulation::original, Regression::lwr));
  EXPECT_LE(lwr_orig.quality.reproduction_rmse, 3e-3);
}

TEST(Dmp, EulerAndRk4AgreeAndRk4Converges) {
  LearnParams pe = params();
  pe.integrator = Integrator::euler;
  const Skill rk = learn_skill(fixtures::smooth_demo(), params());
  const Skill eu = learn_skill(fixtures::smooth_demo(), pe);
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  const Trajectory a = rollout(SkillModel(rk), r), b = rollout(SkillModel(eu), r);
  double diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff = std::max(diff, (a.samples[i].position - b.samples[i].position).norm());
  EXPECT_LT(diff, 2e-3);
  EXPECT_GT(diff, 1e-7);  // Euler is first order: visibly different
  // RK4: halving the sub-step changes nothing measurable.
  RolloutRequest fine = r;
  fine.dt = 5e-4;
  const Trajectory c = rollout(SkillModel(rk), fine);
  EXPECT_NEAR((c.samples.back().position - a.samples.back().position).norm(), 0, 1e-9);
}

TEST(Dmp, TemporalScalingKeepsThePath) {
  const Skill s = learn_skill(fixtures::smooth_demo(), params());
  const SkillModel m(s);
  RolloutRequest fast, slow;
  fast.continue_past_tau = slow.continue_past_tau = false;
  fast.dt = 0.002;
  slow.dt = 0.004;
  slow.duration = 2 * s.tau;
  const Trajectory a = rollout(m, fast), b = rollout(m, slow);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NEAR(b.samples.back().t, 2 * s.tau, 1e-9);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR((a.samples[i].position - b.samples[i].position).norm(), 0, 1e-7);
    EXPECT_NEAR((a.samples[i].velocity - 2 * b.samples[i].velocity).norm(), 0, 1e-6);
  }
}

TEST(Dmp, OutputSpacingAndDerivativesAreConsistent) {
  const Skill s = learn_skill(fixtures::smooth_demo(), params());
  RolloutRequest r;
  r.dt = 0.01;
  r.continue_past_tau = false;
  EXPECT_EQ(rollout(SkillModel(s), r).size(), 201u);
  r.dt = 0.002;
  const Trajectory t = rollout(SkillModel(s), r);
  EXPECT_EQ(t.size(), 1001u);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    EXPECT_NEAR(t.samples[i].t, 0.002 * static_cast<double>(i), 1e-12);
    const Vec3 v_fd = (t.samples[i + 1].position - t.samples[i - 1].position) / 0.004;
    EXPECT_NEAR((v_fd - t.samples[i].velocity).norm(), 0, 1e-4);
    const Vec3 a_fd = (t.samples[i + 1].velocity - t.samples[i - 1].velocity) / 0.004;
    EXPECT_NEAR((a_fd - t.samples[i].acceleration).norm(), 0, 5e-3);
  }
}

TEST(Dmp, ContinuationStopsAtTheCap) {
  EXPECT_EQ(RolloutRequest{}.max_overtime, 0.1);  // settling: at most 10 % of tau by default
  EXPECT_EQ(RolloutRequest{}.goal_tolerance, 1e-3);
  const Skill s = learn_skill(fixtures::smooth_demo(), params());
  RolloutRequest r = shifted(s);
  r.continue_past_tau = true;
  r.goal_tolerance = 1e-12;  // unreachable
  r.max_overtime = 0.25;
  r.dt = 0.01;
  const Trajectory t = rollout(SkillModel(s), r);
  EXPECT_FALSE(t.reached_goal);
  EXPECT_NEAR(t.samples.back().t, 1.25 * s.tau, 1e-9);
}

TEST(Dmp, ReplayKeepsTheDemosOrientationProfile) {
  // The demo's profile at its own samples (orientation_follows=demo, the default); turned by the
  // path's heading with orientation_follows=heading (tests/unit/dmp/orientation_follows_test.cpp).
  const Demonstration demo = fixtures::smooth_demo();
  LearnParams turned = params();
  turned.orientation_follows = OrientationFollows::heading;
  const Skill s = learn_skill(demo, turned);
  const SkillModel m(s);
  RolloutRequest r = shifted(s);
  r.dt = 1.0 / 30;
  const Quat R(spatial_scaling(s.goal - s.start, s.extent, *r.goal - *r.start).heading);
  const Trajectory t = rollout(m, r);
  ASSERT_EQ(t.size(), demo.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_LT(angular_distance(t.samples[i].orientation, R * demo.orientation[i]), 1e-6) << i;
  LearnParams paper = params();
  paper.orientation_follows = OrientationFollows::demo;
  const Trajectory kept = rollout(SkillModel(learn_skill(demo, paper)), r);
  for (std::size_t i = 0; i < kept.size(); ++i)
    EXPECT_LT(angular_distance(kept.samples[i].orientation, demo.orientation[i]), 1e-6) << i;
  // A requested start orientation rotates the whole profile so it starts there.
  const Quat turn = quat_z(30 * kDeg);
  r.start_orientation = turn * demo.orientation.front();
  const Trajectory rotated = rollout(m, r);
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_LT(angular_distance(rotated.samples[i].orientation, turn * demo.orientation[i]), 1e-6);
  // Angular velocity matches the profile's rate of turn.
  const std::size_t k = 30;
  const Vec3 w_fd = rotation_between(t.samples[k - 1].orientation, t.samples[k + 1].orientation) / (2 * r.dt);
  EXPECT_NEAR((w_fd - t.samples[k].angular_velocity).norm(), 0, 0.02);
}

TEST(Dmp, ReplayRefusesAGoalOrientation) {
  const Skill s = learn_skill(fixtures::smooth_demo(), params());
  RolloutRequest r;
  r.goal_orientation = Quat::Identity();
  try {
    rollout(SkillModel(s), r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "goal_orientation");
    EXPECT_NE(std::string(e.what()).find("orientation=dmp or euler"), std::string::npos);  // and how to get one
  }
}

TEST(Dmp, QuaternionDmpReachesARotatedGoalWithinTarget) {
  // Target: goal orientation error <= 0.01 deg for a goal rotated 20 deg beyond the demo's.
  LearnParams p = params();
  p.orientation = OrientationMode::dmp;
  const Skill s = learn_skill(fixtures::smooth_demo(), p);
  EXPECT_LT(s.quality.orientation_rmse_deg, 0.1);
  const Vec3 axis = rotation_between(s.start_orientation, s.goal_orientation).normalized();
  const Quat beyond = quat_exp(0.5 * 20 * kDeg * axis) * s.goal_orientation;
  RolloutRequest r;
  r.dt = 1e-3;
  r.goal_orientation = beyond;
  r.continue_past_tau = false;
  const Trajectory t = rollout(SkillModel(s), r);
  EXPECT_LE(angular_distance(t.samples.back().orientation, beyond) / kDeg, 0.01);
  EXPECT_NEAR(angular_distance(t.samples.front().orientation, s.start_orientation), 0, 1e-12);
}

TEST(Dmp, GripperTimingIsKeptByPhase) {
  const Demonstration demo = fixtures::smooth_demo();
  const Skill s = learn_skill(demo, params());
  ASSERT_EQ(s.grip_events.size(), 2u);
  RolloutRequest r = shifted(s);
  r.duration = 3.0;
  r.dt = 0.001;
  const Trajectory t = rollout(SkillModel(s), r);
  double closes = -1, opens = -1;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t.samples[i].gripper > t.samples[i - 1].gripper) closes = t.samples[i].t;
    if (t.samples[i].gripper < t.samples[i - 1].gripper) opens = t.samples[i].t;
  }
  // The demo closes between samples at 20 % and 23 % of its duration, opens near 80 %.
  const double one_sample = 3.0 / 60;
  EXPECT_NEAR(closes / 3.0, 0.2, one_sample / 3.0 + 1e-3);
  EXPECT_NEAR(opens / 3.0, 0.8, one_sample / 3.0 + 1e-3);
}

TEST(Dmp, ForcingTableMatchesTheExactSum) {
  LearnParams p = params();
  p.orientation = OrientationMode::dmp;
  const SkillModel m(learn_skill(fixtures::smooth_demo(), p));
  double worst = 0, scale = 0;
  for (double u = 0; u < 2.9; u += 0.000731) {
    Forcing a, b;
    m.forcing(u, a);
    m.forcing_exact(u, b);
    for (std::size_t c = 0; c < a.size(); ++c) {
      worst = std::max(worst, std::abs(a[c] - b[c]));
      scale = std::max(scale, std::abs(b[c]));
    }
  }
  EXPECT_LT(worst, 2e-6 * scale);
}

TEST(Dmp, BadDemonstrationsAreRefusedWithTheField) {
  auto field_of = [](Demonstration d, LearnParams p = {}) {
    try {
      learn_skill(d, p);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  Demonstration d = fixtures::smooth_demo();
  EXPECT_EQ(field_of(fixtures::smooth_demo(0.5, 30)), "bases");  // 16 samples < 30 bases
  Demonstration nan = d;
  nan.position[7].y() = std::nan("");
  EXPECT_EQ(field_of(nan), "demo.position");
  Demonstration back = d;
  back.t[10] = back.t[9];
  EXPECT_EQ(field_of(back), "demo.t");
  LearnParams bad;
  bad.bases = 0;
  EXPECT_EQ(field_of(d, bad), "bases");
}

TEST(Dmp, BadRequestsAreRefusedWithTheField) {
  const SkillModel m(learn_skill(fixtures::smooth_demo(), params(Formulation::original)));
  auto field_of = [&](RolloutRequest r) {
    try {
      rollout(m, r);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  RolloutRequest same;
  same.start = same.goal = Vec3(0.4, 0.1, 0.3);
  EXPECT_EQ(field_of(same), "goal");  // start == goal: the original form has nothing to scale
  RolloutRequest nan;
  nan.start = Vec3(std::nan(""), 0, 0);
  EXPECT_EQ(field_of(nan), "start");
  RolloutRequest far;
  far.goal = Vec3(1e9, 0, 0);
  EXPECT_EQ(field_of(far), "goal");
  RolloutRequest tiny;
  tiny.dt = 1e-4;
  tiny.max_samples = 1000;
  EXPECT_EQ(field_of(tiny), "dt");
  RolloutRequest zero;
  zero.duration = 0;
  EXPECT_EQ(field_of(zero), "duration");
  RolloutRequest inf;
  inf.dt = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_of(inf), "dt");
}

TEST(Dmp, DefaultSubstepIsAccurate) {
  // The default sub-step (10 ms) against a 0.1 ms reference: position RK4 and the second-order
  // quaternion step both far below any robot's resolution.
  LearnParams p = params();
  p.orientation = OrientationMode::dmp;
  const SkillModel m(learn_skill(fixtures::smooth_demo(), p));
  RolloutRequest r = shifted(m.skill());
  r.dt = 0.01;
  const Trajectory coarse = rollout(m, r);
  r.max_substep = 1e-4;
  const Trajectory fine = rollout(m, r);
  ASSERT_EQ(coarse.size(), fine.size());
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    EXPECT_LT((coarse.samples[i].position - fine.samples[i].position).norm(), 1e-7);
    EXPECT_LT(angular_distance(coarse.samples[i].orientation, fine.samples[i].orientation), 1e-4);
  }
  // The quaternion step is second order: halving the step quarters the error.
  auto error_at = [&](double h) {
    RolloutRequest q = r;
    q.max_substep = h;
    q.dt = 0.008;
    const Trajectory a = rollout(m, q);
    q.max_substep = 1e-4;
    const Trajectory b = rollout(m, q);
    double e = 0;
    for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, angular_distance(a.samples[i].orientation, b.samples[i].orientation));
    return e;
  };
  const double ratio = error_at(0.008) / error_at(0.004);
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
}

TEST(Dmp, PositionRegressionLearnsANoisyDemoToItsNoiseLevel) {
  // A tracker's 2 mm of noise per axis (3.5 mm RMS as a vector) at 30 Hz: fit in position space
  // (the default), the rollout stays closer to the clean path than the samples are (its start and
  // goal are noisy samples themselves); fit to forcing targets from the noisy second
  // derivatives, it drifts by centimetres.
  const Demonstration clean = fixtures::smooth_demo();
  Demonstration noisy = clean;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 2e-3);
  for (Vec3& p : noisy.position) p += Vec3(noise(rng), noise(rng), noise(rng));
  LearnParams by_position;
  const Skill s = learn_skill(noisy, by_position);
  const double to_clean = measure_reproduction(s, clean).reproduction_rmse;
  EXPECT_LE(to_clean, 2.5e-3);
  EXPECT_LE(s.quality.reproduction_rmse, 3.5e-3);
  LearnParams by_forcing;
  by_forcing.regression = Regression::ridge;
  const double forcing_to_clean = measure_reproduction(learn_skill(noisy, by_forcing), clean).reproduction_rmse;
  EXPECT_GT(forcing_to_clean, 5 * to_clean) << to_clean << " vs " << forcing_to_clean;
}

TEST(Basis, CentresUniformInTimeAndHalfHeightMidwayToTheNext) {
  // Hand-computed against the library: c_i = exp(-alpha_s i / (N - 1)) (uniform in t / tau,
  // c_0 = 1, c_{N-1} = s(tau) = 0.01), h_i = 4 ln 2 / (c_i - c_{i+1})^2. Each Gaussian is at half
  // height midway to its next centre; the next one, narrower, is below half there (for 30 bases,
  // psi_4 = 0.39 midway between c_3 and c_4): they do not cross at half height. The last one uses
  // the gap before it.
  const Basis b(30, std::log(100.0));
  EXPECT_NEAR(b.phase(1.0), 0.01, 1e-15);
  EXPECT_NEAR(b.centres()[0], 1.0, 1e-15);
  EXPECT_NEAR(b.centres()[29], 0.01, 1e-15);
  for (int i = 0; i < 30; ++i) EXPECT_NEAR(b.centres()[i], std::exp(-std::log(100.0) * i / 29.0), 1e-15);
  std::vector<double> psi(30);
  for (int i = 0; i + 1 < 30; ++i) {
    const double gap = b.centres()[i] - b.centres()[i + 1];
    EXPECT_NEAR(b.widths()[i], 4 * std::log(2.0) / (gap * gap), 1e-9 * b.widths()[i]);
    b.activations(0.5 * (b.centres()[i] + b.centres()[i + 1]), psi.data());
    EXPECT_NEAR(psi[static_cast<std::size_t>(i)], 0.5, 1e-12);
    if (i + 2 < 30) {  // the last one shares the gap before it
      EXPECT_LT(psi[static_cast<std::size_t>(i) + 1], 0.49);
    }
  }
  b.activations(0.5 * (b.centres()[3] + b.centres()[4]), psi.data());
  EXPECT_NEAR(psi[4], 0.39, 0.01);
  // The forcing regressors: s psi_i / sum psi.
  std::vector<double> shape(30);
  const double s = 0.37;
  b.shape(s, shape.data());
  b.activations(s, psi.data());
  double sum = 0;
  for (double p : psi) sum += p;
  for (int i = 0; i < 30; ++i)
    EXPECT_NEAR(shape[static_cast<std::size_t>(i)], s * psi[static_cast<std::size_t>(i)] / sum, 1e-14);
}

namespace {
// A quartic demo (five-point differences are exact on it), with its closed-form derivatives.
struct QuarticDemo {
  double tau = 2.0;
  int n = 61;
  Vec3 x0{0.4, -0.3, 0.2}, a{0.05, -0.02, 0.03}, b{0.04, 0.03, -0.01}, c{-0.01, 0.005, 0.004};
  Vec3 pos(double t) const { return x0 + t * t * (a + t * (b + t * c)); }
  Vec3 vel(double t) const { return t * (2 * a + t * (3 * b + t * 4 * c)); }
  Vec3 acc(double t) const { return 2 * a + t * (6 * b + t * 12 * c); }
  Demonstration demo() const {
    Demonstration d;
    for (int i = 0; i < n; ++i) {
      const double t = tau * i / (n - 1);
      d.t.push_back(t);
      d.position.push_back(pos(t));
      d.orientation.push_back(Quat::Identity());
      d.grip.push_back(0);
    }
    return d;
  }
  // The original form's forcing target at fit row r: the samples, then at rest at the goal for
  // tau/5 (F = 0 there); and the row's phase time.
  int rows() const { return n + std::max(3, (n - 1) / 5); }
  double row_u(int r) const { return static_cast<double>(r) / (n - 1); }
  double target(int r, int axis, double K, double D) const {
    if (r >= n) return 0;
    const double t = tau * row_u(r), g = pos(tau)[axis];
    return tau * tau * acc(t)[axis] - K * (g - pos(t)[axis]) + D * tau * vel(t)[axis];
  }
};
}  // namespace

TEST(Dmp, LwrWeightsAreThePapersFormulaOnTheUndividedTarget) {
  // Hand-computed for the original form: on a quartic demo the forcing target is
  // F = tau^2 x'' - K (g - x) + D tau x' in closed form, and LWR's weight per basis is
  // w_i = sum(psi_i xi F) / sum(psi_i xi^2) with xi = s (g - x0) (the print would also divide F
  // by (g - x0)).
  const QuarticDemo q;
  const LearnParams p = params(Formulation::original, Regression::lwr);
  const Skill s = fit_skill(q.demo(), p);
  const Basis basis(p.bases, p.alpha_s);
  std::vector<double> psi(static_cast<std::size_t>(p.bases));
  for (int axis = 0; axis < 3; ++axis) {
    const double span = q.pos(q.tau)[axis] - q.x0[axis];
    std::vector<double> num(psi.size(), 0.0), den(psi.size(), 0.0);
    for (int r = 0; r < q.rows(); ++r) {
      const double sp = basis.phase(q.row_u(r)), xi = sp * span, F = q.target(r, axis, 156.25, 25);
      basis.activations(sp, psi.data());
      for (std::size_t i = 0; i < psi.size(); ++i) {
        num[i] += psi[i] * xi * F;
        den[i] += psi[i] * xi * xi;
      }
    }
    for (std::size_t i = 0; i < psi.size(); ++i) {
      const double w = num[i] / den[i];
      EXPECT_NEAR(s.position_weights(axis, static_cast<Eigen::Index>(i)), w, 1e-6 * std::max(1.0, std::abs(w)))
          << "axis " << axis << " basis " << i;
    }
  }
}

TEST(Dmp, RidgeFitsTheForcingTargetInClosedForm) {
  // The forcing target pinned by hand (tau^2 x'', not the print's tau x''): ridge on the
  // normalized bases solves (A^T A + lambda I) v = A^T F, w = v / (g - x0) for the original form.
  const QuarticDemo q;
  const LearnParams p = params(Formulation::original, Regression::ridge);
  const Skill s = fit_skill(q.demo(), p);
  const Basis basis(p.bases, p.alpha_s);
  Eigen::MatrixXd A(q.rows(), p.bases);
  std::vector<double> row(static_cast<std::size_t>(p.bases));
  for (int r = 0; r < q.rows(); ++r) {
    basis.shape(basis.phase(q.row_u(r)), row.data());
    for (int i = 0; i < p.bases; ++i) A(r, i) = row[static_cast<std::size_t>(i)];
  }
  Eigen::MatrixXd gram = A.transpose() * A;
  gram.diagonal().array() += p.ridge_lambda;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd F(q.rows());
    for (int r = 0; r < q.rows(); ++r) F[r] = q.target(r, axis, 156.25, 25);
    const Eigen::VectorXd w = gram.ldlt().solve(A.transpose() * F) / (q.pos(q.tau)[axis] - q.x0[axis]);
    for (int i = 0; i < p.bases; ++i)
      EXPECT_NEAR(s.position_weights(axis, i), w[i], 1e-6 * std::max(1.0, std::abs(w[i]))) << "axis " << axis << " basis " << i;
  }
}

TEST(Dmp, AStartTimeAndSegmentPlanFromMidMotion) {
  // Replanning mid-motion (ROS dmp's t_0 and seg_length): from the state a full rollout has at
  // t0, the plan starts at t0 with that state, the phase and gripper of t0, covers the segment
  // asked for, and, planned to the end, still arrives; at t0 = 0 it is the full rollout itself.
  const Skill s = learn_skill(fixtures::smooth_demo(), LearnParams{});
  const SkillModel model(s);
  ASSERT_EQ(s.grip_events.size(), 2u);
  RolloutRequest r = shifted(s);
  const Trajectory full = rollout(model, r);
  const auto k = static_cast<std::size_t>(std::lround(0.6 / r.dt));  // t0 = 0.6 s
  const TrajectorySample& at = full.samples[k];
  RolloutRequest mid = r;
  mid.start = at.position;
  mid.start_velocity = at.velocity;
  mid.start_time = at.t;
  mid.segment = 0.5;
  const Trajectory seg = rollout(model, mid);
  ASSERT_EQ(seg.size(), static_cast<std::size_t>(std::lround(0.5 / r.dt)) + 1);
  EXPECT_DOUBLE_EQ(seg.samples.front().t, at.t);
  EXPECT_NEAR(seg.samples.back().t, at.t + 0.5, 1e-12);
  EXPECT_LT((seg.samples.front().position - at.position).norm(), 1e-15);
  EXPECT_LT((seg.samples.front().velocity - at.velocity).norm(), 1e-12);
  for (std::size_t i = 0; i < seg.size(); ++i)  // the same gripper schedule, by time
    EXPECT_EQ(seg.samples[i].gripper, full.samples[k + i].gripper) << "t " << seg.samples[i].t;
  // Planned to the end, it arrives. (It is not the full plan's remainder: as in ROS dmp, the
  // start -> goal scaling is taken from the state given, docs/dmp.md#replanning.)
  mid.segment.reset();
  const Trajectory rest = rollout(model, mid);
  EXPECT_LT((rest.samples.back().position - *r.goal).norm(), 1e-3);
  EXPECT_NEAR(rest.samples.back().t, full.samples.back().t, 0.2);
  RolloutRequest zero = r;
  zero.start_time = 0;
  zero.segment = 100;
  const Trajectory same = rollout(model, zero);
  ASSERT_EQ(same.size(), full.size());
  EXPECT_EQ(same.samples.back().position, full.samples.back().position);
  // Out of range: named.
  for (const auto& [t0, segment, field] : {std::tuple{s.tau, 1.0, "start_time"}, std::tuple{-0.1, 1.0, "start_time"},
                                           std::tuple{0.0, 0.0, "segment"}}) {
    RolloutRequest bad = r;
    bad.start_time = t0;
    bad.segment = segment;
    try {
      rollout(model, bad);
      FAIL() << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field);
    }
  }
}

TEST(Dmp, StartsWithTheRequestedVelocityAndStillArrives) {
  // Replanning from a moving state (ROS dmp's x_dot_0): the first sample moves at the given
  // velocity, and the trajectory still ends at the goal.
  const Skill s = learn_skill(fixtures::smooth_demo(), LearnParams{});
  RolloutRequest r = shifted(s);
  r.start_velocity = Vec3(0.2, -0.1, 0.05);
  r.continue_past_tau = true;
  const Trajectory t = rollout(SkillModel(s), r);
  EXPECT_LT((t.samples.front().velocity - *r.start_velocity).norm(), 1e-12);
  const Vec3 slope = (t.samples[1].position - t.samples[0].position) / r.dt;
  EXPECT_LT((slope - *r.start_velocity).norm(), 0.01);
  EXPECT_LT((t.samples.back().position - *r.goal).norm(), 1e-3);
  // At rest by default; out of bounds refused naming the field.
  EXPECT_EQ(rollout(SkillModel(s), shifted(s)).samples.front().velocity, Vec3::Zero());
  r.start_velocity = Vec3(20, 0, 0);
  try {
    rollout(SkillModel(s), r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "start_velocity");
  }
}
