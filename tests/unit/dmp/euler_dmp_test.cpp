// orientation=euler: the paper's modified DMP on the hand's yaw, pitch and roll (its conclusion),
// and the angle bookkeeping it needs (learn/dmp/euler_angles.hpp, docs/dmp.md#orientation-orientation).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/dmp/euler_angles.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

LearnParams euler_params() {
  LearnParams p;
  p.orientation = OrientationMode::euler;
  return p;
}

// The smooth demo with its orientation replaced: the hand's angles `ypr(s)` for s in [0, 1].
template <class F>
Demonstration demo_with_hand_angles(F ypr) {
  Demonstration d = fixtures::smooth_demo();
  for (std::size_t i = 0; i < d.size(); ++i) d.orientation[i] = gripper_from_hand_euler(ypr(d.t[i] / d.t.back()));
  return d;
}

Demonstration hand_demo() { return fixtures::hand_turn_demo(); }

RolloutRequest on_time(double dt = 1e-3) {
  RolloutRequest r;
  r.dt = dt;
  r.continue_past_tau = false;
  return r;
}
}  // namespace

TEST(EulerAngles, RoundTripThroughTheGripperFrame) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3, 3), pitch(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 e(angle(rng), pitch(rng), angle(rng));
    const Quat q = gripper_from_hand_euler(e);
    EXPECT_NEAR(angular_distance(q, gripper_from_hand(quat_from_euler({e[0], e[1], e[2]}))), 0, 1e-12);
    EXPECT_LT((hand_euler_near(q, e) - e).norm(), 1e-9) << i;
  }
  // A flat hand's gripper frame is at gimbal lock in its own angles, the hand frame is not.
  EXPECT_NEAR(euler_from_quat(gripper_from_hand(Quat::Identity())).pitch, std::numbers::pi / 2, 1e-9);
  EXPECT_LT(hand_euler_near(gripper_from_hand(Quat::Identity()), Vec3::Zero()).norm(), 1e-12);
}

TEST(EulerAngles, NearestTakesWholeTurnsAndTheOtherBranch) {
  // Yaw 3.3 rad reads back as -2.98 rad; near a reference of 3.2 it is 3.3.
  const Quat q = gripper_from_hand_euler(Vec3(3.3, 0.2, -0.1));
  EXPECT_NEAR(hand_euler_near(q, Vec3(3.2, 0, 0))[0], 3.3, 1e-9);
  EXPECT_NEAR(hand_euler_near(q, Vec3(0, 0, 0))[0], 3.3 - 2 * std::numbers::pi, 1e-9);
  // Pitch 100 deg is the branch (psi + pi, 80 deg, phi + pi); near a pitch of 95 deg it stays 100.
  const Vec3 steep(0.4, 100 * kDeg, 0.3);
  const Vec3 near = hand_euler_near(gripper_from_hand_euler(steep), Vec3(0.4, 95 * kDeg, 0.3));
  EXPECT_LT((near - steep).norm(), 1e-9);
}

TEST(EulerAngles, GimbalLockSplitsTheDeterminedSumNearTheReference) {
  for (const double sign : {1.0, -1.0}) {
    // At pitch +-90 deg only yaw - sign * roll matters: two settings give one rotation.
    const Quat a = gripper_from_hand_euler(Vec3(0.5, sign * std::numbers::pi / 2, 0.2));
    const Quat b = gripper_from_hand_euler(Vec3(0.5 + 0.3, sign * std::numbers::pi / 2, 0.2 + sign * 0.3));
    EXPECT_NEAR(angular_distance(a, b), 0, 1e-7);
    const Vec3 ref(0.1, sign * 1.4, -0.2);
    const Vec3 e = hand_euler_near(a, ref);
    EXPECT_NEAR(angular_distance(gripper_from_hand_euler(e), a), 0, 1e-6);
    // The split nearest the reference: yaw and roll move by the same amount.
    EXPECT_NEAR(std::abs(e[0] - ref[0]), std::abs(e[2] - ref[2]), 1e-9);
    EXPECT_LT(std::abs(e[0] - ref[0]), 0.5);
  }
}

TEST(EulerAngles, PathIsContinuousWhereThePitchPassesNinetyDegrees) {
  std::vector<Quat> qs;
  std::vector<Vec3> truth;
  for (int i = 0; i <= 40; ++i) {
    const Vec3 e(0.3 + 0.01 * i, (70 + i) * kDeg, -0.2);  // pitch 70 .. 110 deg
    truth.push_back(e);
    qs.push_back(gripper_from_hand_euler(e));
  }
  const std::vector<Vec3> path = hand_euler_path(qs);
  ASSERT_EQ(path.size(), qs.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    // At 90 deg itself (i = 20) only yaw - roll is determined: split from the sample before.
    if (i != 20) {
      EXPECT_LT((path[i] - truth[i]).norm(), 1e-6) << i;
    }
    if (i > 0) {
      EXPECT_LT((path[i] - path[i - 1]).norm(), 0.03) << i;
    }
    EXPECT_NEAR(angular_distance(gripper_from_hand_euler(path[i]), qs[i]), 0, 1e-9);
  }
}

TEST(EulerAngles, AngularVelocityMatchesTheRotationsFiniteDifference) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3, 3), pitch(-1.4, 1.4), rate(-2, 2);
  for (int i = 0; i < 100; ++i) {
    const Vec3 e(angle(rng), pitch(rng), angle(rng)), rates(rate(rng), rate(rng), rate(rng));
    const double h = 1e-6;
    const Vec3 numeric = rotation_between(gripper_from_hand_euler(e - h * rates), gripper_from_hand_euler(e + h * rates)) / (2 * h);
    EXPECT_LT((angular_velocity_from_euler_rates(e, rates) - numeric).norm(), 1e-6) << i;
  }
}

TEST(EulerDmp, ReproducesTheDemosOrientation) {
  const Skill s = learn_skill(hand_demo(), euler_params());
  EXPECT_LT(s.quality.orientation_rmse_deg, 0.05);
  EXPECT_GT(s.quality.orientation_rmse_deg, 0);  // measured, not the replay's zero
  const Trajectory t = rollout(SkillModel(s), on_time());
  EXPECT_NEAR(angular_distance(t.samples.front().orientation, s.start_orientation), 0, 1e-12);
}

TEST(EulerDmp, ADemoStartingAtGimbalLockTakesItsSplitFromTheSamplesAfter) {
  // The smooth demo's hand starts at pitch -90 deg, where only yaw + roll is defined: the path's
  // first samples take the split of the ones after them, so the angles move smoothly (no jump of
  // ~120 deg between the first two samples) and the demo is learned as well as away from the lock.
  const Demonstration demo = fixtures::smooth_demo();
  const std::vector<Vec3> path = hand_euler_path(demo.orientation);
  // Near the lock yaw and roll turn fastest (~6 deg per frame here); before, the second sample
  // jumped ~120 deg.
  for (std::size_t i = 1; i < path.size(); ++i) EXPECT_LT((path[i] - path[i - 1]).norm(), 10 * kDeg) << i;
  const Skill s = learn_skill(demo, euler_params());
  const Trajectory t = rollout(SkillModel(s), on_time());
  EXPECT_NEAR(angular_distance(t.samples.front().orientation, s.start_orientation), 0, 1e-9);
  EXPECT_LT(s.quality.orientation_rmse_deg, 0.1);
}

TEST(EulerDmp, NearGimbalLockStaysBoundedButLosesAccuracy) {
  // A hand tipping over 0.5 deg from pointing straight down: its yaw and roll swing by ~180 deg
  // within the pass. Measured: the Euler DMP 0.38 deg RMS from the demo (the quaternion DMP
  // 0.013 deg), its peak angular speed 2.15 rad/s where the demo's is 1.77 (docs/dmp.md).
  const Demonstration demo = fixtures::hand_tip_over_demo(0.5);
  const Skill euler = learn_skill(demo, euler_params());
  LearnParams quat_params;
  quat_params.orientation = OrientationMode::dmp;
  const Skill quat = learn_skill(demo, quat_params);
  EXPECT_LT(euler.quality.orientation_rmse_deg, 1.0);
  EXPECT_GT(euler.quality.orientation_rmse_deg, 5 * quat.quality.orientation_rmse_deg);
  auto peak_speed = [](const Trajectory& t) {
    double peak = 0;
    for (const TrajectorySample& x : t.samples) peak = std::max(peak, x.angular_velocity.norm());
    return peak;
  };
  LearnParams replay;
  const Trajectory demo_path = rollout(SkillModel(learn_skill(demo, replay)), on_time());
  EXPECT_LT(peak_speed(rollout(SkillModel(euler), on_time())), 1.5 * peak_speed(demo_path));
}

TEST(EulerDmp, IsThePapersModifiedDmpOnTheHandsAngles) {
  // The rollout's angles obey tau^2 e'' = K (g - e) - D tau e' - K (g - e0) s + K f(s), with f the
  // skill's own forcing: checked by central differences of a fine rollout at interior samples.
  const Skill s = learn_skill(hand_demo(), euler_params());
  const SkillModel m(s);
  RolloutRequest r = on_time(1e-3);
  r.goal_orientation = quat_exp(0.5 * 15 * kDeg * Vec3(0, 0, 1)) * s.goal_orientation;
  const Trajectory t = rollout(m, r);
  std::vector<Quat> qs;
  for (const TrajectorySample& x : t.samples) qs.push_back(x.orientation);
  const std::vector<Vec3> e = hand_euler_path(qs);
  const Vec3 e0 = e.front(), g = hand_euler_near(*r.goal_orientation, m.euler_goal());
  EXPECT_LT((e0 - m.euler_start()).norm(), 1e-12);
  const double tau = s.tau, K = s.params.stiffness, D = m.damping(), h = r.dt;
  double worst = 0;
  for (std::size_t i = 50; i + 50 < e.size(); i += 97) {
    const Vec3 vel = (e[i + 1] - e[i - 1]) / (2 * h), acc = (e[i + 1] - 2 * e[i] + e[i - 1]) / (h * h);
    const double u = t.samples[i].t / tau;
    Forcing f;
    m.forcing_exact(u, f);
    const double phase = std::exp(-s.params.alpha_s * u);
    const Vec3 rhs = K * (g - e[i]) - D * tau * vel - K * (g - e0) * phase + K * Vec3(f[3], f[4], f[5]);
    worst = std::max(worst, (tau * tau * acc - rhs).norm());
  }
  // Against the size of its terms (K |g - e0|, ~140 rad/s^2 here): a missing or different term
  // would leave residuals of that order, the central differences leave ~1e-5 of it.
  EXPECT_LT(worst, 1e-4 * K * (g - e0).norm());
  // The served angular velocity is the Euler rates' (checked against the samples' rotation).
  for (std::size_t i = 100; i + 1 < t.size(); i += 300) {
    const Vec3 numeric = rotation_between(t.samples[i - 1].orientation, t.samples[i + 1].orientation) / (2 * h);
    EXPECT_LT((t.samples[i].angular_velocity - numeric).norm(), 1e-3 * (1 + numeric.norm()));
  }
}

TEST(EulerDmp, ReachesARequestedGoalOrientation) {
  // Goals 20 deg beyond the demo's, about the demo's own rotation axis and about another one.
  const Skill s = learn_skill(hand_demo(), euler_params());
  const Vec3 own = rotation_between(s.start_orientation, s.goal_orientation).normalized();
  for (const Vec3& axis : {own, Vec3(0, 0, 1), Vec3(1, 0, 0)}) {
    RolloutRequest r = on_time();
    r.goal_orientation = quat_exp(0.5 * 20 * kDeg * axis) * s.goal_orientation;
    const Trajectory t = rollout(SkillModel(s), r);
    // The modified form arrives late (as for the position, docs/dmp.md): 0.4-0.52 deg at tau
    // here, where the quaternion DMP is within 0.01 deg.
    EXPECT_LT(angular_distance(t.samples.back().orientation, *r.goal_orientation) / kDeg, 0.6);
  }
}

TEST(EulerDmp, TurnsTheShortWayAcrossTheAngleWrap) {
  // A hand turning from yaw 160 to 175 deg, asked to end at yaw -170 deg (190 deg): the rollout
  // turns 15 deg past 180, not 345 deg back.
  const Demonstration demo = demo_with_hand_angles([](double s) { return Vec3((160 + 15 * s) * kDeg, 0.1, 0.2); });
  const Skill s = learn_skill(demo, euler_params());
  RolloutRequest r = on_time();
  r.goal_orientation = gripper_from_hand_euler(Vec3(-170 * kDeg, 0.1, 0.2));
  const Trajectory t = rollout(SkillModel(s), r);
  double travelled = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    travelled += angular_distance(t.samples[i - 1].orientation, t.samples[i].orientation);
  EXPECT_LT(travelled / kDeg, 40);
  EXPECT_LT(angular_distance(t.samples.back().orientation, *r.goal_orientation) / kDeg, 0.5);
}

TEST(EulerDmp, StartOrientationShiftsTheGoalWithIt) {
  // Only a start asked for: the goal turns with it (as the quaternion DMP does), and the whole
  // profile is the demo's, turned.
  const Skill s = learn_skill(hand_demo(), euler_params());
  const Quat turn = quat_z(0.3);
  RolloutRequest r = on_time();
  r.start_orientation = turn * s.start_orientation;
  const Trajectory t = rollout(SkillModel(s), r);
  EXPECT_NEAR(angular_distance(t.samples.front().orientation, *r.start_orientation), 0, 1e-9);
  EXPECT_LT(angular_distance(t.samples.back().orientation, turn * s.goal_orientation) / kDeg, 0.5);
}

TEST(EulerDmp, JsonKeepsTheEulerWeights) {
  const Skill s = learn_skill(hand_demo(), euler_params());
  const Json j = to_json(s);
  ASSERT_TRUE(j["orientation"].contains("euler_weights"));
  const Skill back = skill_from_json(j);
  EXPECT_EQ(back.params.orientation, OrientationMode::euler);
  EXPECT_TRUE(back.euler_weights.isApprox(s.euler_weights, 1e-15));
  const Trajectory a = rollout(SkillModel(s), on_time()), b = rollout(SkillModel(back), on_time());
  EXPECT_NEAR(angular_distance(a.samples[777].orientation, b.samples[777].orientation), 0, 1e-12);
  EXPECT_EQ(back.euler_start, s.euler_start);
  EXPECT_EQ(back.euler_goal, s.euler_goal);
  // Without them an euler skill is refused, naming the field; other modes do not write them.
  for (const char* field : {"euler_weights", "euler_start", "euler_goal"}) {
    Json bad = j;
    bad["orientation"].erase(field);
    try {
      skill_from_json(bad);
      FAIL() << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), std::string("orientation.") + field);
    }
  }
  EXPECT_FALSE(to_json(learn_skill(fixtures::smooth_demo(), LearnParams{}))["orientation"].contains("euler_weights"));
}

TEST(EulerDmp, EveryRegressionLearnsTheAngles) {
  for (const Regression reg : {Regression::position, Regression::ridge, Regression::lwr}) {
    LearnParams p = euler_params();
    p.regression = reg;
    const Skill s = learn_skill(hand_demo(), p);
    EXPECT_EQ(s.euler_weights.cols(), p.bases);
    EXPECT_LT(s.quality.orientation_rmse_deg, reg == Regression::lwr ? 1.0 : 0.1) << to_string(reg);
  }
}
