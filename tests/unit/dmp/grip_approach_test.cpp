// The grip approached as the hand does (docs/dmp.md#grip-approach): with grip_approach=hand (the
// default), around each grip event the generalized path is turned by W R^T about the grip point
// (W the hand's turn, R the path's), so the hand comes to the object as the demo's did: with
// orientation_follows=demo (the default) the demo's approach itself, scaled; with heading, turned
// about the vertical. The start, the goal, the grip points and the path away from the grips stay
// the plain rollout's (grip_approach=path), and the deformation is smooth (a plateau in phase time).
#include <gtest/gtest.h>

#include <numbers>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "learn/dmp/grip_approach.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/dmp/spatial_scaling.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

// A demo whose grip points lie far from its start and goal (0.5 m of transport), so each has a
// whole neighbourhood: the smooth demo stretched twice.
Demonstration long_demo() {
  Demonstration d = fixtures::hand_turn_demo();
  const Vec3 origin = d.position.front();
  for (Vec3& p : d.position) p = origin + 2 * (p - origin);
  return d;
}

Skill learned(OrientationFollows follows, GripApproach approach = GripApproach::hand) {
  LearnParams p;
  p.orientation_follows = follows;
  p.grip_approach = approach;
  return learn_skill(long_demo(), p);
}

// The demo's start, and its goal turned `deg` about the vertical through the start and `drop` m lower.
RolloutRequest tilted(const Skill& s, double deg, double drop, double dt = 1e-3) {
  RolloutRequest r;
  r.start = s.start;
  r.goal = s.start + Eigen::AngleAxisd(deg * kDeg, Vec3::UnitZ()) * (s.goal - s.start) + Vec3(0, 0, -drop);
  r.dt = dt;
  r.continue_past_tau = false;
  return r;
}

// The hand's turn W for a request: the identity (demo), R's heading (heading).
Mat3 hand_turn(OrientationFollows follows, const SpatialScaling& sc) {
  return follows == OrientationFollows::heading ? sc.heading : Mat3::Identity();
}

constexpr OrientationFollows kTurning[] = {OrientationFollows::demo, OrientationFollows::heading};
}  // namespace

TEST(GripApproach, DefaultIsTheHandAndAnOldSkillDocumentThePath) {
  EXPECT_EQ(LearnParams{}.grip_approach, GripApproach::hand);
  EXPECT_EQ(LearnParams{}.orientation_follows, OrientationFollows::demo);
  Json doc = to_json(learned(OrientationFollows::demo));
  EXPECT_EQ(doc["params"]["grip_approach"], "hand");
  doc["params"].erase("grip_approach");  // learned before the choice existed: serves what it did
  EXPECT_EQ(skill_from_json(doc).params.grip_approach, GripApproach::path);
  doc["params"]["grip_approach"] = "path";
  EXPECT_EQ(skill_from_json(doc).params.grip_approach, GripApproach::path);
  doc["params"]["grip_approach"] = "sideways";
  EXPECT_THROW(skill_from_json(doc), InputError);
}

TEST(GripApproach, NeighbourhoodsLieInsideTheMovementAroundEachGrip) {
  const Skill s = learned(OrientationFollows::demo);
  const SkillModel m(s);
  ASSERT_EQ(s.grip_events.size(), 2u);
  const auto& n = m.grip_neighbourhoods();
  ASSERT_EQ(n.size(), 2u);
  EXPECT_LE(n[0].window.end, n[1].window.begin);  // cut halfway between the two grips at most
  for (std::size_t i = 0; i < n.size(); ++i) {
    EXPECT_DOUBLE_EQ(n[i].u, s.grip_events[i].u);
    EXPECT_GE(n[i].window.begin, 0);
    EXPECT_LT(n[i].window.begin, n[i].window.full);
    EXPECT_LE(n[i].window.full, n[i].u);
    EXPECT_GE(n[i].window.held, n[i].u);
    EXPECT_LT(n[i].window.held, n[i].window.end);
    EXPECT_LE(n[i].window.end, 1);
  }
  EXPECT_TRUE(SkillModel(learned(OrientationFollows::demo, GripApproach::path)).grip_neighbourhoods().empty());
}

TEST(GripApproach, NearAGripThePathIsTheDemosTurnedAsTheHandAndAwayTheScaledPath) {
  // A goal turned 50 deg and 20 cm lower: T turns and tilts. Where the weight is full, the path's
  // displacement from the grip point is s W (x_d - x_d(u_grip)); outside every neighbourhood it is
  // the plain scaled path (grip_approach=path); start, goal and the grip points are the plain path's.
  for (const OrientationFollows follows : kTurning) {
    const Skill hand = learned(follows), plain = learned(follows, GripApproach::path);
    const SkillModel hm(hand), pm(plain);
    const RolloutRequest r = tilted(hand, 50, 0.2, 1.0 / 240);  // the grips at 5/12 and 19/12 s fall on samples
    RolloutRequest own = r;
    own.start.reset();
    own.goal.reset();
    const Trajectory a = rollout(hm, r), b = rollout(pm, r), demo = rollout(pm, own);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), demo.size());
    const SpatialScaling sc = spatial_scaling(hand.goal - hand.start, hand.extent, *r.goal - *r.start);
    const double scale = (*r.goal - *r.start).norm() / (hand.goal - hand.start).norm();
    const Mat3 W = hand_turn(follows, sc);
    ASSERT_GT(Eigen::AngleAxisd(Mat3(W * sc.rotation.transpose())).angle(), 10 * kDeg);
    double worst_full = 0, worst_outside = 0, worst_plain = 0;
    std::size_t full = 0, outside = 0;
    for (const GripNeighbourhood& n : hm.grip_neighbourhoods()) {
      const auto g = static_cast<std::size_t>(std::lround(n.u * hand.tau / r.dt));
      ASSERT_NEAR(a.samples[g].t, n.u * hand.tau, 1e-9);
      EXPECT_LT((a.samples[g].position - b.samples[g].position).norm(), 1e-6) << "grip point " << n.u;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double u = a.samples[i].t / hand.tau;
        if (u < n.window.full || u > n.window.held) continue;
        const Vec3 want = scale * W * (demo.samples[i].position - demo.samples[g].position);
        worst_full = std::max(worst_full, (a.samples[i].position - a.samples[g].position - want).norm());
        worst_plain = std::max(worst_plain, (b.samples[i].position - b.samples[g].position - want).norm());
        ++full;
      }
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double u = a.samples[i].t / hand.tau;
      bool inside = false;
      for (const GripNeighbourhood& n : hm.grip_neighbourhoods()) inside |= u > n.window.begin && u < n.window.end;
      if (inside) continue;
      worst_outside = std::max(worst_outside, (a.samples[i].position - b.samples[i].position).norm());
      ++outside;
    }
    const char* name = to_string(follows);
    EXPECT_GT(full, 50u) << name;
    EXPECT_GT(outside, 10u) << name;
    EXPECT_LT(worst_full, 1e-6) << name;
    EXPECT_GT(worst_plain, 0.01) << name;  // the plain path near the grip is turned otherwise, by centimetres
    EXPECT_LT(worst_outside, 1e-12) << name;
    EXPECT_LT((a.samples.front().position - *r.start).norm(), 1e-12) << name;
    EXPECT_LT((a.samples.back().position - b.samples.back().position).norm(), 1e-12) << name;
  }
}

TEST(GripApproach, TheApproachSeenFromTheHandIsTheDemos) {
  // What it is for: where the weight is full, the direction the hand moves in, seen from the hand,
  // is the demo's (the hand turned by W, the path near the grip by s W); on the plain path it is not.
  for (const OrientationFollows follows : kTurning) {
    const Skill hand = learned(follows), plain = learned(follows, GripApproach::path);
    const SkillModel hm(hand), pm(plain);
    const RolloutRequest r = tilted(hand, 30, 0.2, 1e-2);
    RolloutRequest own = r;
    own.start.reset();
    own.goal.reset();
    const Trajectory a = rollout(hm, r), b = rollout(pm, r), demo = rollout(hm, own);
    double worst = 0, worst_plain = 0;
    std::size_t seen = 0;
    auto angle = [](const TrajectorySample& s, const Vec3& seen0) {
      return std::acos(std::clamp((s.orientation.conjugate() * s.velocity).normalized().dot(seen0), -1.0, 1.0));
    };
    for (const GripNeighbourhood& n : hm.grip_neighbourhoods())
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double u = a.samples[i].t / hand.tau;
        if (u < n.window.full || u > n.window.held || demo.samples[i].velocity.norm() < 0.02) continue;
        const Vec3 seen0 = (demo.samples[i].orientation.conjugate() * demo.samples[i].velocity).normalized();
        worst = std::max(worst, angle(a.samples[i], seen0));
        worst_plain = std::max(worst_plain, angle(b.samples[i], seen0));
        ++seen;
      }
    EXPECT_GT(seen, 10u) << to_string(follows);
    EXPECT_LT(worst, 1e-6) << to_string(follows);
    EXPECT_GT(worst_plain, 10 * kDeg) << to_string(follows);
  }
}

TEST(GripApproach, SmoothAtAnyDtAndTheSamePathWhenSlower) {
  // Velocity and acceleration are the position's derivatives: their differences from central
  // differences of the samples shrink fourfold with dt halved (the error of the differences
  // themselves; a wrong term would stay). The jerk has no step: its change between samples halves
  // with dt (the plateau's ramps are C3). And a rollout twice as long is the same path.
  const Skill hand = learned(OrientationFollows::demo);
  const SkillModel hm(hand);
  struct Worst {
    double v = 0, a = 0, jerk_step = 0;
  };
  auto worst_at = [&](double dt) {
    const Trajectory t = rollout(hm, tilted(hand, -40, 0.25, dt));
    Worst w;
    const auto& s = t.samples;
    for (std::size_t i = 2; i + 2 < s.size(); ++i) {
      w.v = std::max(w.v, ((s[i + 1].position - s[i - 1].position) / (2 * dt) - s[i].velocity).norm());
      w.a = std::max(w.a, ((s[i + 1].velocity - s[i - 1].velocity) / (2 * dt) - s[i].acceleration).norm());
      const Vec3 j0 = (s[i].acceleration - s[i - 1].acceleration) / dt, j1 = (s[i + 1].acceleration - s[i].acceleration) / dt;
      w.jerk_step = std::max(w.jerk_step, (j1 - j0).norm());
    }
    return w;
  };
  const Worst coarse = worst_at(1e-3), fine = worst_at(5e-4);
  EXPECT_LT(fine.v, 0.3 * coarse.v);
  EXPECT_LT(fine.a, 0.3 * coarse.a);
  EXPECT_LT(fine.jerk_step, 0.6 * coarse.jerk_step);
  const RolloutRequest r = tilted(hand, -40, 0.25);
  RolloutRequest slow = r;
  slow.duration = 2 * hand.tau;
  const Trajectory a = rollout(hm, r), b = rollout(hm, slow);
  ASSERT_EQ(b.size(), 2 * a.size() - 1);
  for (std::size_t i = 0; i < a.size(); i += 10) EXPECT_LT((b.samples[2 * i].position - a.samples[i].position).norm(), 1e-6) << i;
}

TEST(GripApproach, NothingChangesWhereThePathTurnsAsTheHand) {
  // heading, a goal turned about the vertical alone: the path turns as the hand does. demo, the
  // start->goal vector kept (T = I): neither turns. path: both turn by R.
  auto same = [](OrientationFollows follows, const RolloutRequest& r) {
    const Trajectory a = rollout(SkillModel(learned(follows)), r), b = rollout(SkillModel(learned(follows, GripApproach::path)), r);
    double worst = a.size() == b.size() ? 0 : 1;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      worst = std::max(worst, (a.samples[i].position - b.samples[i].position).norm());
    return worst;
  };
  const Skill s = learned(OrientationFollows::demo);
  EXPECT_LT(same(OrientationFollows::heading, tilted(s, 70, 0, 1e-2)), 1e-9);
  RolloutRequest shifted = tilted(s, 0, 0, 1e-2);
  *shifted.start += Vec3(0.05, -0.1, 0.03);
  *shifted.goal += Vec3(0.05, -0.1, 0.03);
  EXPECT_LT(same(OrientationFollows::demo, shifted), 1e-9);
  EXPECT_LT(same(OrientationFollows::path, tilted(s, 50, 0.2, 1e-2)), 1e-9);
}
