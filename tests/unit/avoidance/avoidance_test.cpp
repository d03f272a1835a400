// The obstacle coupling term (learn/avoidance/obstacle_coupling.hpp) and the clearance report
// (learn/avoidance/clearance.hpp): Park's dynamic potential is zero at rest and moving away,
// pushes back and turns aside while approaching, never exceeds its bound; the rollout's seam adds
// exactly the term (a zero term leaves every sample as it was) and a coupled rollout made slower
// follows the same path (what time scaling to the robot's limits relies on); a rollout through a
// sphere is steered clear of it; the term fades out at the edge of its influence and reaches the
// rollout low-passed in phase time, so a coupled path's acceleration has no step.
#include <gtest/gtest.h>

#include <cmath>

#include "learn/avoidance/clearance.hpp"
#include "learn/avoidance/obstacle_coupling.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "tests/support/smooth_demo.hpp"

namespace mimic::avoidance {
namespace {

GripperShape cube_shape(double half = 0.02) {
  GripperShape s;
  ToolBox b;
  b.half_extents = Vec3::Constant(half);
  s.parts.push_back(b);
  return s;
}

Obstacle sphere(Vec3 c, double r, double margin = 0.02) {
  Obstacle o;
  o.shape = Obstacle::Shape::sphere;
  o.centre = c;
  o.radius = r;
  o.margin = margin;
  return o;
}

CouplingState state(Vec3 x, Vec3 v) { return {0.5, x, v, Vec3(1, 0, 0), Quat::Identity(), 0}; }

TEST(ObstacleCoupling, ZeroAtRestAndMovingAway) {
  const std::vector<Obstacle> o = {sphere({0.2, 0, 0}, 0.05)};
  const GripperShape shape = cube_shape();
  const ObstacleCoupling c(o, shape, 156.25);
  EXPECT_EQ(c.term(state({0.1, 0, 0}, Vec3::Zero())), Vec3::Zero());
  EXPECT_EQ(c.term(state({0.1, 0, 0}, {-0.5, 0, 0})), Vec3::Zero());  // away
  EXPECT_EQ(c.term(state({0.1, 0, 0}, {0, 0.5, 0})), Vec3::Zero());   // alongside
  EXPECT_EQ(c.term(state({-0.5, 0, 0}, {0.5, 0, 0})), Vec3::Zero());  // beyond its influence
}

TEST(ObstacleCoupling, PushesBackAndTurnsAsideWhileApproaching) {
  const std::vector<Obstacle> o = {sphere({0.2, 0, 0}, 0.05)};
  const GripperShape shape = cube_shape();
  const ObstacleCoupling c(o, shape, 156.25);
  const Vec3 head_on = c.term(state({0.05, 0, 0}, {0.5, 0, 0}));
  EXPECT_LT(head_on.x(), 0);
  EXPECT_NEAR(head_on.y(), 0, 1e-12);
  const Vec3 glancing = c.term(state({0.05, 0, 0}, {0.5, 0.2, 0}));
  EXPECT_LT(glancing.x(), 0);
  EXPECT_GT(glancing.y(), 0);  // further the way it already goes aside
  // Nearer pushes harder.
  EXPECT_GT(c.term(state({0.09, 0, 0}, {0.5, 0, 0})).norm(), head_on.norm());
}

TEST(ObstacleCoupling, NeverExceedsItsBound) {
  const std::vector<Obstacle> o = {sphere({0.2, 0, 0}, 0.05), sphere({0.2, 0.1, 0}, 0.05), sphere({0.2, -0.1, 0}, 0.05)};
  const GripperShape shape = cube_shape();
  const double K = 156.25;
  const ObstacleCoupling c(o, shape, K, CouplingGains{1e3});
  for (double x = -0.1; x < 0.3; x += 0.01)
    EXPECT_LE(c.term(state({x, 0.01, 0}, {30, 1, 0})).norm(), K * CouplingGains::kMaxPull * (1 + 1e-12));
}

TEST(ObstacleCoupling, FadesToZeroAtTheEdgeOfItsInfluence) {
  const std::vector<Obstacle> o = {sphere({0.3, 0, 0}, 0.05)};
  const GripperShape shape = cube_shape();
  const ObstacleCoupling c(o, shape, 156.25, CouplingGains{1.0});
  // The cube's face is 0.21 - x from the sphere's margin: the term starts at x = 0.06 (p =
  // kInfluence). Untapered, it would start there at (0.1 / 0.15)^2 = 44 % of its value a taper's
  // width further in; tapered, from nothing (one 0.1 mm step in: 1e-5 of it).
  double first_x = 0;
  for (double x = -0.2; x < 0.2; x += 1e-4) {
    if (c.potential_term(state({x, 0, 0}, {0.5, 0, 0})).norm() > 0) {
      first_x = x;
      break;
    }
  }
  ASSERT_NE(first_x, 0);
  const double at_edge = c.potential_term(state({first_x, 0, 0}, {0.5, 0, 0})).norm();
  const double inside = c.potential_term(state({first_x + CouplingGains::kTaper, 0, 0}, {0.5, 0, 0})).norm();
  EXPECT_NEAR(first_x, 0.06, 2e-4);
  EXPECT_LT(at_edge, 1e-4 * inside);  // no step where the obstacle comes into influence
}

TEST(ObstacleCoupling, ReachesTheRolloutLowPassedInPhase) {
  const std::vector<Obstacle> o = {sphere({0.2, 0, 0}, 0.05)};
  const GripperShape shape = cube_shape();
  const ObstacleCoupling c(o, shape, 156.25);
  const auto at = [](double u, Vec3 x) { return CouplingState{u, x, {0.5, 0, 0}, Vec3(1, 0, 0), Quat::Identity(), 0}; };
  EXPECT_EQ(c.term(at(0.40, {-0.5, 0, 0})), Vec3::Zero());  // out of influence
  // The raw term steps (the gripper jumps near the obstacle); what the rollout gets moves toward
  // it at the filter's rate, not at once.
  const Vec3 raw = c.potential_term(at(0.401, {0.05, 0, 0}));
  const Vec3 first = c.term(at(0.401, {0.05, 0, 0}));
  // The filter takes the raw term as a ramp between its calls (0 to raw over 0.001).
  const double h = 0.001, T = CouplingGains::kSmoothing;
  const double a = 1 - T / h * (1 - std::exp(-h / T));
  EXPECT_LT(a, 0.05);
  EXPECT_NEAR((first - a * raw).norm(), 0, 1e-12 * raw.norm());
  Vec3 last = first;
  for (double u = 0.402; u < 0.40 + 10 * CouplingGains::kSmoothing; u += 0.001) last = c.term(at(u, {0.05, 0, 0}));
  EXPECT_LT((last - raw).norm(), 1e-3 * raw.norm());  // and settles on it
  // A call at a phase not after the last (a new rollout) starts afresh at the raw term.
  EXPECT_EQ(c.term(at(0.0, {0.05, 0, 0})), c.potential_term(at(0.0, {0.05, 0, 0})));
}

class ZeroCoupling final : public Coupling {
 public:
  Vec3 term(const CouplingState&) const override { return Vec3::Zero(); }
  void append_key(std::string& key) const override { key += "zero;"; }
};

SkillModel demo_skill() { return SkillModel(learn_skill(fixtures::smooth_demo(), LearnParams{})); }

TEST(ObstacleCoupling, TheSeamAddsExactlyTheTerm) {
  const SkillModel model = demo_skill();
  RolloutRequest r;
  const Trajectory plain = rollout(model, r);
  const ZeroCoupling zero;
  r.coupling = &zero;
  const Trajectory coupled = rollout(model, r);
  ASSERT_EQ(plain.size(), coupled.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    ASSERT_EQ(plain.samples[i].position, coupled.samples[i].position) << i;
    ASSERT_EQ(plain.samples[i].velocity, coupled.samples[i].velocity) << i;
  }
}

// The demo's path with a sphere on it, halfway.
std::vector<Obstacle> sphere_on_path(const SkillModel& model) {
  const Trajectory plain = rollout(model, RolloutRequest{});
  const Vec3 mid = plain.samples[plain.size() / 2].position;
  return {sphere(mid, 0.03)};
}

TEST(ObstacleCoupling, SteersARolloutClear) {
  const SkillModel model = demo_skill();
  const std::vector<Obstacle> o = sphere_on_path(model);
  const GripperShape shape = cube_shape();
  RolloutRequest r;
  EXPECT_LT(clearances(rollout(model, r), o, shape)[0].distance, 0);  // straight through it
  // 0.3: the schedule's (plan/obstacle_plan.hpp) first strength that clears this sphere head-on.
  const ObstacleCoupling c(o, shape, model.stiffness(), CouplingGains{0.3});
  r.coupling = &c;
  // The push brakes the approach, so the path arrives late: given the time, it converges on
  // the goal (the term is zero at rest: the goal stays the DMP's attractor).
  r.max_overtime = 0.5;
  const Trajectory steered = rollout(model, r);
  const std::vector<Clearance> k = clearances(steered, o, shape);
  EXPECT_TRUE(k[0].kept) << k[0].distance;
  EXPECT_LT(steered.goal_distance, 0.01);  // and still reaches the goal
}

TEST(ObstacleCoupling, ASlowerCoupledRolloutFollowsTheSamePath) {
  const SkillModel model = demo_skill();
  const std::vector<Obstacle> o = sphere_on_path(model);
  const GripperShape shape = cube_shape();
  const ObstacleCoupling c(o, shape, model.stiffness(), CouplingGains{0.1});
  RolloutRequest r;
  r.coupling = &c;
  r.max_substep = 1e-3;
  r.continue_past_tau = false;
  const Trajectory fast = rollout(model, r);
  const Trajectory slow = rollout(model, time_scaled(r, 2.0, model.skill().tau));
  ASSERT_GE(slow.size(), 2 * fast.size() - 2);
  double worst = 0;
  for (std::size_t i = 0; i < fast.size(); ++i)
    worst = std::max(worst, (fast.samples[i].position - slow.samples[2 * i].position).norm());
  EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace mimic::avoidance
