// orientation_follows (docs/dmp.md#scaled-exactly): with `path` (the default) the served
// orientation turns with the generalized path by the rotation R of the scaled form's T, in every
// orientation mode, so the hand meets the object as it did in the demo; with `heading` by R's
// turn about the vertical only; with `demo` (the paper's) it is the demo's whatever the path's
// turn; where T = I nothing turns.
#include <gtest/gtest.h>

#include <numbers>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "core/json/json_codec.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/dmp/spatial_scaling.hpp"
#include "tests/support/generalization.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

Skill learned(OrientationMode mode, OrientationFollows follows, const Demonstration& demo = fixtures::hand_turn_demo()) {
  LearnParams p;
  p.orientation = mode;
  p.orientation_follows = follows;
  p.grip_approach = GripApproach::path;  // the plain path: near the grips it turns with the hand (grip_approach_test.cpp)
  return learn_skill(demo, p);
}

// The demo's start and its goal turned `deg` about the vertical through the start.
RolloutRequest turned_goal(const Skill& s, double deg, double dt) {
  RolloutRequest r;
  r.start = s.start;
  r.goal = s.start + Eigen::AngleAxisd(deg * kDeg, Vec3::UnitZ()) * (s.goal - s.start);
  r.dt = dt;
  r.continue_past_tau = false;
  return r;
}

constexpr OrientationMode kModes[] = {OrientationMode::replay, OrientationMode::dmp, OrientationMode::euler};
}  // namespace

TEST(OrientationFollows, DefaultIsTheDemoAsIsAnOldSkillDocument) {
  EXPECT_EQ(LearnParams{}.orientation_follows, OrientationFollows::demo);
  const Skill s = learned(OrientationMode::replay, OrientationFollows::path);
  Json doc = to_json(s);
  EXPECT_EQ(doc["params"]["orientation_follows"], "path");
  EXPECT_EQ(skill_from_json(doc).params.orientation_follows, OrientationFollows::path);
  // Learned before the parameter existed: it serves what it was learned to.
  doc["params"].erase("orientation_follows");
  EXPECT_EQ(skill_from_json(doc).params.orientation_follows, OrientationFollows::demo);
  doc["params"]["orientation_follows"] = "heading";
  EXPECT_EQ(skill_from_json(doc).params.orientation_follows, OrientationFollows::heading);
  doc["params"]["orientation_follows"] = "sideways";
  EXPECT_THROW(skill_from_json(doc), InputError);
}

TEST(OrientationFollows, AGoalTurnedAboutTheVerticalTurnsEverySampleByR) {
  // The goal turned 90 deg about the vertical through the start: R is that turn, and every served
  // orientation is R times the one the demo's frame gives (orientation_follows=demo), the angular
  // velocity with it; the replayed profile at the demo's own samples is R times the demo's.
  const Demonstration demo = fixtures::hand_turn_demo();
  const Quat R(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitZ()));
  for (const OrientationMode mode : kModes) {
    const Skill path = learned(mode, OrientationFollows::path), fixed = learned(mode, OrientationFollows::demo);
    const RolloutRequest r = turned_goal(path, 90, 1e-3);
    ASSERT_LT(angular_distance(Quat(spatial_scaling(path.goal - path.start, path.extent, *r.goal - *r.start).rotation), R), 1e-9);
    const Trajectory turned = rollout(SkillModel(path), r), kept = rollout(SkillModel(fixed), r);
    ASSERT_EQ(turned.size(), kept.size());
    for (std::size_t i = 0; i < turned.size(); i += 7) {
      EXPECT_LT(angular_distance(turned.samples[i].orientation, R * kept.samples[i].orientation), 1e-9)
          << to_string(mode) << " sample " << i;
      EXPECT_LT((turned.samples[i].angular_velocity - R * kept.samples[i].angular_velocity).norm(), 1e-9)
          << to_string(mode) << " sample " << i;
      EXPECT_LT((turned.samples[i].position - kept.samples[i].position).norm(), 1e-12);  // the path is the same
    }
    // The two differ (the test would hold for no turn at all otherwise).
    EXPECT_GT(angular_distance(turned.samples.front().orientation, kept.samples.front().orientation), 89 * kDeg);
  }
  const Skill s = learned(OrientationMode::replay, OrientationFollows::path);
  const double spacing = demo.t[1] - demo.t[0];
  const Trajectory at_samples = rollout(SkillModel(s), turned_goal(s, 90, spacing));
  ASSERT_EQ(at_samples.size(), demo.size());
  for (std::size_t i = 0; i < demo.size(); ++i)
    EXPECT_LT(angular_distance(at_samples.samples[i].orientation, R * demo.orientation[i]), 1e-6) << i;
}

TEST(OrientationFollows, TheApproachInTheHandsFrameIsTheDemos) {
  // What the turn is for: the direction the hand moves in, seen from the hand, is the demo's for
  // a goal turned and tilted (T = s R maps the velocity, R the hand), and not with the demo's
  // orientation kept.
  const Skill path = learned(OrientationMode::replay, OrientationFollows::path);
  const Skill fixed = learned(OrientationMode::replay, OrientationFollows::demo);
  RolloutRequest r = turned_goal(path, 60, 1e-2);
  *r.goal += Vec3(0, 0, -0.1);  // and tilted
  const RolloutRequest own = turned_goal(path, 0, 1e-2);
  const Trajectory demo_like = rollout(SkillModel(path), own), turned = rollout(SkillModel(path), r),
                   kept = rollout(SkillModel(fixed), r);
  ASSERT_EQ(turned.size(), demo_like.size());
  double worst_turned = 0, worst_kept = 0;
  for (std::size_t i = 0; i < turned.size(); ++i) {
    const Vec3 v0 = demo_like.samples[i].velocity;
    if (v0.norm() < 0.05) continue;
    const Vec3 seen0 = (demo_like.samples[i].orientation.conjugate() * v0).normalized();
    const Vec3 seen = (turned.samples[i].orientation.conjugate() * turned.samples[i].velocity).normalized();
    const Vec3 seen_kept = (kept.samples[i].orientation.conjugate() * kept.samples[i].velocity).normalized();
    worst_turned = std::max(worst_turned, std::acos(std::clamp(seen.dot(seen0), -1.0, 1.0)));
    worst_kept = std::max(worst_kept, std::acos(std::clamp(seen_kept.dot(seen0), -1.0, 1.0)));
  }
  EXPECT_LT(worst_turned, 1e-6);
  EXPECT_GT(worst_kept, 30 * kDeg);
}

TEST(OrientationFollows, HeadingTurnsAboutTheVerticalAlone) {
  // A goal turned 60 deg and 10 cm lower: R turns and tilts; `heading` turns every sample by the
  // 60 deg about the vertical alone (the demo's tilt against gravity kept), `path` by R.
  const Quat yaw(Eigen::AngleAxisd(60 * kDeg, Vec3::UnitZ()));
  for (const OrientationMode mode : kModes) {
    const Skill heading = learned(mode, OrientationFollows::heading), path = learned(mode, OrientationFollows::path),
                fixed = learned(mode, OrientationFollows::demo);
    RolloutRequest r = turned_goal(heading, 60, 1e-2);
    *r.goal += Vec3(0, 0, -0.1);
    const SpatialScaling sc = spatial_scaling(heading.goal - heading.start, heading.extent, *r.goal - *r.start);
    ASSERT_LT(angular_distance(Quat(sc.heading), yaw), 1e-9);
    ASSERT_GT(angular_distance(Quat(sc.rotation), yaw), 5 * kDeg);
    const Trajectory h = rollout(SkillModel(heading), r), p = rollout(SkillModel(path), r), k = rollout(SkillModel(fixed), r);
    for (std::size_t i = 0; i < h.size(); i += 5) {
      EXPECT_LT(angular_distance(h.samples[i].orientation, yaw * k.samples[i].orientation), 1e-9) << to_string(mode) << " " << i;
      EXPECT_LT(angular_distance(p.samples[i].orientation, Quat(sc.rotation) * k.samples[i].orientation), 1e-9)
          << to_string(mode) << " " << i;
    }
  }
  // A pure turn about the vertical: heading and path are the same rotation.
  const Skill s = learned(OrientationMode::replay, OrientationFollows::heading);
  const SpatialScaling flat = spatial_scaling(s.goal - s.start, s.extent, Eigen::AngleAxisd(1.0, Vec3::UnitZ()) * (s.goal - s.start));
  EXPECT_LT(angular_distance(Quat(flat.heading), Quat(flat.rotation)), 1e-9);
}

TEST(OrientationFollows, NoTurnWhereTIsTheIdentity) {
  // A shifted start and goal (the start->goal vector kept) and a loop (its vector too short to
  // turn by): T = I, and the orientation is the demo's in every mode.
  for (const OrientationMode mode : kModes) {
    const Skill path = learned(mode, OrientationFollows::path), fixed = learned(mode, OrientationFollows::demo);
    RolloutRequest r;
    r.start = path.start + Vec3(0.1, -0.05, 0.02);
    r.goal = path.goal + Vec3(0.1, -0.05, 0.02);
    r.dt = 1e-2;
    const Trajectory a = rollout(SkillModel(path), r), b = rollout(SkillModel(fixed), r);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_LT(angular_distance(a.samples[i].orientation, b.samples[i].orientation), 1e-12) << to_string(mode) << " " << i;
  }
  const Demonstration loop = fixtures::loop_demo();
  const Skill path = learned(OrientationMode::replay, OrientationFollows::path, loop);
  const Skill fixed = learned(OrientationMode::replay, OrientationFollows::demo, loop);
  RolloutRequest r;
  r.start = path.start;
  r.goal = path.start + Vec3(-0.001, 0.001, 0);  // the loop's 5 mm vector turned 135 deg
  r.dt = 1e-2;
  const Trajectory a = rollout(SkillModel(path), r), b = rollout(SkillModel(fixed), r);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_LT(angular_distance(a.samples[i].orientation, b.samples[i].orientation), 1e-12) << i;
}

TEST(OrientationFollows, ARequestedStartOrientationSetsTheTurn) {
  // Asked for, the start orientation decides the turn W = q_start q0*: the replayed profile is W
  // times the demo's as before; the orientation DMP is moved with it as a whole (start, goal and
  // its forcing), and a requested goal is still reached.
  const Quat asked = Quat(Eigen::AngleAxisd(40 * kDeg, Vec3::UnitX())) * fixtures::hand_turn_demo().orientation.front();
  for (const OrientationMode mode : kModes) {
    const Skill path = learned(mode, OrientationFollows::path);
    RolloutRequest r = turned_goal(path, 90, 1e-2);
    const Trajectory own = rollout(SkillModel(path), turned_goal(path, 0, 1e-2));
    r.start_orientation = asked;
    const Trajectory t = rollout(SkillModel(path), r);
    const Quat W = asked * own.samples.front().orientation.conjugate();
    for (std::size_t i = 0; i < t.size(); ++i)
      EXPECT_LT(angular_distance(t.samples[i].orientation, W * own.samples[i].orientation), 1e-9) << to_string(mode) << " " << i;
    if (mode == OrientationMode::dmp) {
      r.goal_orientation = Quat(Eigen::AngleAxisd(20 * kDeg, Vec3::UnitZ())) * W * path.goal_orientation;
      r.continue_past_tau = true;
      const Trajectory g = rollout(SkillModel(path), r);
      EXPECT_LT(angular_distance(g.samples.front().orientation, asked), 1e-9);
      EXPECT_LT(angular_distance(g.samples.back().orientation, *r.goal_orientation), 0.1 * kDeg);
    }
  }
}
