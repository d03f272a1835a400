// Planning around obstacles (plan/obstacle_plan.hpp), randomized as ruckig tests its generator:
// random obstacles (spheres, boxes, cylinders, on or near the path) x random start/goal pairs
// in the Panda's workspace. Every plan either keeps every margin, checked here by a reference
// (points sampled on every face of the gripper's boxes at every sample: each at least the margin
// from the obstacle, and never nearer than the clearance reported), or says it does not (what a
// face answers with a 422); never a path through an obstacle reported clear. Within the robot's
// limits either way. Without obstacles the plan is today's: the rollout within limits, as
// robot/limited_trajectory.hpp makes it.
#include <gtest/gtest.h>

#include <random>

#include "learn/dmp/learn_skill.hpp"
#include "learn/avoidance/obstacle_coupling.hpp"
#include "plan/limited_rollout.hpp"
#include "tests/support/smooth_demo.hpp"

namespace mimic::plan {
namespace {

const robot::Robot& panda() { return robot::Robot::panda(); }
const SkillModel& skill() {
  static const SkillModel m(learn_skill(fixtures::hand_turn_demo(), LearnParams{}));
  return m;
}

// The reference: the smallest distance of points on the gripper's boxes (a 5 x 5 grid on every
// face) to the obstacle, over the trajectory: never less than the true distance.
double sampled_clearance(const Trajectory& t, const Obstacle& o, const GripperShape& shape) {
  double best = 1e9;
  std::vector<OrientedBox> boxes;
  for (const TrajectorySample& s : t.samples) {
    if (point_distance(o, s.position).distance - shape.reach() > best) continue;
    shape.place(s.position, s.orientation, gripper_closed(s.gripper), boxes);
    for (const OrientedBox& b : boxes)
      for (int f = 0; f < 6; ++f)
        for (int i = 0; i <= 4; ++i)
          for (int j = 0; j <= 4; ++j) {
            Vec3 q;
            const int axis = f / 2;
            q[axis] = (f % 2 ? 1 : -1) * b.half_extents[axis];
            q[(axis + 1) % 3] = (i / 2.0 - 1) * b.half_extents[(axis + 1) % 3];
            q[(axis + 2) % 3] = (j / 2.0 - 1) * b.half_extents[(axis + 2) % 3];
            best = std::min(best, point_distance(o, b.centre + b.rotation * q).distance);
          }
  }
  return best;
}

TEST(ObstaclePlan, RandomObstaclesAreClearedOrTheAnswerSaysSo) {
#ifdef MIMIC_SANITIZED
  const int cases = 16;
#else
  const int cases = 30;
#endif
  std::mt19937 rng(3701);
  std::uniform_real_distribution<double> u(0, 1);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  int clear = 0, steered = 0, detoured = 0, refused = 0, blocked = 0;
  for (int k = 0; k < cases; ++k) {
    RolloutRequest r;
    r.start = Vec3(in(0.3, 0.55), in(-0.35, -0.1), in(0.15, 0.3));
    r.goal = Vec3(in(0.3, 0.55), in(0.1, 0.35), in(0.15, 0.3));
    PlanOptions options;
    const Trajectory plain = plan_trajectory(skill(), r, panda(), options).limited.trajectory;
    const int count = 1 + static_cast<int>(rng() % 3);
    for (int i = 0; i < count; ++i) {
      // On the plain path, a little beside it, from a sample past the start's neighbourhood.
      const Vec3 at = plain.samples[plain.size() / 5 + rng() % (plain.size() * 3 / 5)].position + Vec3(in(-0.04, 0.04), in(-0.04, 0.04), in(-0.04, 0.04));
      Obstacle o;
      o.margin = in(0.01, 0.03);
      switch (rng() % 3) {
        case 0: o.shape = Obstacle::Shape::sphere, o.radius = in(0.02, 0.05); break;
        case 1: o.shape = Obstacle::Shape::box, o.half_extents = Vec3(in(0.01, 0.04), in(0.01, 0.04), in(0.01, 0.04)), o.yaw = in(-1.5, 1.5); break;
        default: o.shape = Obstacle::Shape::cylinder, o.radius = in(0.015, 0.04), o.half_height = in(0.02, 0.06); break;
      }
      o.centre = at;
      options.obstacles.obstacles.push_back(o);
    }
    PlannedTrajectory planned;
    try {
      planned = plan_trajectory(skill(), r, panda(), options);
    } catch (const robot::LimitError&) {
      ++refused;  // out of reach: a refusal, not a collision
      continue;
    }
    ASSERT_TRUE(planned.avoidance);
    EXPECT_TRUE(planned.limited.feasibility.within_limits()) << "case " << k;
    const GripperShape shape = gripper_shape_of(options.obstacles);
    const AvoidanceOutcome& a = *planned.avoidance;
    ASSERT_EQ(a.clearances.size(), options.obstacles.obstacles.size());
    bool kept = true;
    for (std::size_t i = 0; i < a.clearances.size(); ++i) {
      const Obstacle& o = options.obstacles.obstacles[i];
      const double reference = sampled_clearance(planned.limited.trajectory, o, shape);
      EXPECT_LE(a.clearances[i].distance, reference + 1e-9) << "case " << k << " obstacle " << i;
      EXPECT_EQ(a.clearances[i].kept, a.clearances[i].distance >= o.margin);
      if (a.clearances[i].kept) {
        EXPECT_GE(reference, o.margin) << "case " << k << " obstacle " << i;
      }
      kept = kept && a.clearances[i].kept;
    }
    // Clear: every margin kept by a path that ends at the goal as the plain path does.
    EXPECT_EQ(a.clear, kept && (planned.limited.trajectory.reached_goal || !plain.reached_goal)) << "case " << k;
    // A request whose start or goal pose is itself within (a centimetre of) a margin has no
    // clear path; the others should mostly find one. The poses the plain path starts and ends
    // at: a coupled path held off the goal is not at it (nor served: plan/limited_rollout.cpp).
    Trajectory ends;
    ends.samples = {plain.samples.front(), plain.samples.back()};
    const std::vector<avoidance::Clearance> at_ends = avoidance::clearances(ends, options.obstacles.obstacles, shape);
    bool open_ends = true;
    for (std::size_t i = 0; i < at_ends.size(); ++i) open_ends = open_ends && at_ends[i].distance >= options.obstacles.obstacles[i].margin + 0.01;
    if (!open_ends) {
      ++blocked;
      continue;
    }
    clear += a.clear;
    steered += a.lambda > 0;
    detoured += !a.detours.empty();
    // A path served as clear ends where the plain path does: at the goal within the request's
    // tolerance, as plain paths are (Trajectory::reached_goal).
    if (a.clear) {
      EXPECT_TRUE(planned.limited.trajectory.reached_goal || !plain.reached_goal)
          << "case " << k << ": " << planned.limited.trajectory.goal_distance << " m from the goal, coupling " << a.lambda;
    }
  }
  std::printf("%d cases: %d out of reach, %d with a start or goal pose at an obstacle; of the rest %d clear, %d steered by the coupling, "
              "%d with detours\n",
              cases, refused, blocked, clear, steered, detoured);
  EXPECT_GT(steered + detoured, 0);
  EXPECT_GE(clear, (cases - refused - blocked) * 3 / 4);
}

TEST(ObstaclePlan, WithoutObstaclesThePlanIsTodays) {
  RolloutRequest r;
  r.start = Vec3(0.4, -0.25, 0.2);
  r.goal = Vec3(0.45, 0.25, 0.25);
  const PlannedTrajectory planned = plan_trajectory(skill(), r, panda(), PlanOptions{});
  EXPECT_FALSE(planned.avoidance);
  const robot::LimitedTrajectory today = robot::limit_trajectory(
      panda(), [&](double factor, Trajectory& t) { rollout_into(skill(), factor == 1 ? r : time_scaled(r, factor, skill().skill().tau), t); },
      robot::LimitOptions{});
  ASSERT_EQ(planned.limited.trajectory.size(), today.trajectory.size());
  for (std::size_t i = 0; i < today.trajectory.size(); ++i) {
    ASSERT_EQ(planned.limited.trajectory.samples[i].position, today.trajectory.samples[i].position) << i;
    ASSERT_EQ(planned.limited.trajectory.samples[i].orientation.coeffs(), today.trajectory.samples[i].orientation.coeffs()) << i;
  }
}

TEST(ObstaclePlan, AnObstacleOffThePathLeavesItAsItWas) {
  RolloutRequest r;
  r.start = Vec3(0.4, -0.25, 0.2);
  r.goal = Vec3(0.45, 0.25, 0.25);
  PlanOptions options;
  const PlannedTrajectory plain = plan_trajectory(skill(), r, panda(), options);
  Obstacle far;
  far.shape = Obstacle::Shape::sphere;
  far.centre = Vec3(-0.5, 0, 0.2);
  far.radius = 0.05;
  options.obstacles.obstacles.push_back(far);
  const PlannedTrajectory planned = plan_trajectory(skill(), r, panda(), options);
  ASSERT_TRUE(planned.avoidance);
  EXPECT_TRUE(planned.avoidance->clear);
  EXPECT_EQ(planned.avoidance->lambda, 0);
  ASSERT_EQ(planned.limited.trajectory.size(), plain.limited.trajectory.size());
  for (std::size_t i = 0; i < plain.limited.trajectory.size(); ++i)
    ASSERT_EQ(planned.limited.trajectory.samples[i].position, plain.limited.trajectory.samples[i].position);
}

// An obstacle on the goal: every coupling brakes the path short of it (there it keeps the
// margin, but is no path for the task), so the answer is the best path that reaches it, not
// clear (a 422 under the strict policy), never a path that stops short reported as clear.
TEST(ObstaclePlan, AnObstacleOnTheGoalIsNotClearedByStoppingShort) {
  RolloutRequest r;
  r.start = Vec3(0.37, -0.34, 0.22);
  r.goal = Vec3(0.51, 0.11, 0.31);
  Obstacle on_goal;
  on_goal.shape = Obstacle::Shape::sphere;
  on_goal.centre = *r.goal;
  on_goal.radius = 0.03;
  PlanOptions options;
  options.obstacles.obstacles.push_back(on_goal);
  options.obstacles.best_effort = true;
  const PlannedTrajectory planned = plan_trajectory(skill(), r, panda(), options);
  ASSERT_TRUE(planned.avoidance);
  EXPECT_FALSE(planned.avoidance->clear);
  // At the goal as the plain path is (within the 1 cm a braked approach may lag).
  const double plain = plan_trajectory(skill(), r, panda(), PlanOptions{}).limited.trajectory.goal_distance;
  EXPECT_LE(planned.limited.trajectory.goal_distance, plain + 0.011) << planned.avoidance->lambda;
  // A coupled rollout alone does stop short of it, keeping the margin.
  const GripperShape shape = gripper_shape_of(options.obstacles);
  const avoidance::ObstacleCoupling c(options.obstacles.obstacles, shape, skill().stiffness(), avoidance::CouplingGains{0.3});
  RolloutRequest coupled = r;
  coupled.coupling = &c;
  const Trajectory short_of_it = rollout(skill(), coupled);
  EXPECT_GT(short_of_it.goal_distance, 0.03);
}

// A cylinder standing under the middle of the path, its top 1 cm below the TCP there: the held
// box (hanging below the TCP) overlaps it on the plain path, and the coupling's local steering is
// not what clears it: a detour (plan/obstacle_detour.hpp) lifts the path over it. The detoured
// plan keeps the margin, ends at the goal as the plain path does, and is the plain path (at the
// same time scale, eased the same) wherever the detour is zero: the start, the goal, the poses
// where the gripper closes and opens. A remembered outcome makes the same trajectory again.
TEST(ObstaclePlan, ADetourLiftsThePathOverAnObstacleBelowItAndLeavesItsEnds) {
  RolloutRequest r;
  r.start = Vec3(0.4, -0.25, 0.2);
  r.goal = Vec3(0.45, 0.25, 0.25);
  const Trajectory plain = plan_trajectory(skill(), r, panda(), PlanOptions{}).limited.trajectory;
  const Vec3 mid = plain.samples[plain.size() / 2].position;
  Obstacle cup;
  cup.name = "cup";
  cup.shape = Obstacle::Shape::cylinder;
  cup.radius = 0.03;
  cup.half_height = 0.5 * (mid.z() - 0.01);
  cup.centre = Vec3(mid.x(), mid.y(), cup.half_height);
  PlanOptions options;
  options.obstacles.obstacles = {cup};
  const GripperShape shape = gripper_shape_of(options.obstacles);
  ASSERT_LT(avoidance::clearances(plain, {cup}, shape)[0].distance, 0);
  const PlannedTrajectory planned = plan_trajectory(skill(), r, panda(), options);
  ASSERT_TRUE(planned.avoidance);
  const AvoidanceOutcome& a = *planned.avoidance;
  ASSERT_EQ(a.detours.size(), 1u);
  EXPECT_EQ(a.lambda, 0);
  EXPECT_TRUE(a.clear);
  EXPECT_GE(a.clearances[0].distance, cup.margin);
  EXPECT_EQ(a.detours[0].offset, Vec3(0, 0, a.detours[0].offset.z()));  // up, over it
  EXPECT_GT(a.detours[0].offset.z(), 0.01);
  EXPECT_TRUE(planned.limited.feasibility.within_limits());
  EXPECT_TRUE(planned.limited.trajectory.reached_goal);
  // The same plan without the detour: identical wherever the detour's weight is zero.
  PlanOutcome undetoured = outcome_of(planned);
  undetoured.planned.avoidance->detours.clear();
  const Trajectory without = replan(skill(), r, options, undetoured).limited.trajectory;
  const Trajectory& with = planned.limited.trajectory;
  ASSERT_EQ(with.size(), without.size());
  // The detour is added in the rollout's phase time, before the ends are eased (robot/ease.hpp:
  // the eased start shifts the served samples' times by planned.limited.eased.start).
  const double tau = planned.limited.scale.factor * skill().skill().tau;
  std::size_t same = 0;
  for (std::size_t i = 0; i < with.size(); ++i) {
    const double u = (with.samples[i].t - planned.limited.eased.start) / tau;
    const avoidance::DetourWeight w = avoidance::detour_weight(a.detours[0], u);
    if (w.w == 0 && w.dw == 0 && w.ddw == 0) {
      ++same;
      ASSERT_EQ(with.samples[i].position, without.samples[i].position) << i;
      ASSERT_EQ(with.samples[i].velocity, without.samples[i].velocity) << i;
    }
    // Where the gripper changes, the detour is zero: the grasp and release poses are the plain path's.
    if (i > 0 && gripper_closed(with.samples[i].gripper) != gripper_closed(with.samples[i - 1].gripper)) {
      EXPECT_EQ(with.samples[i - 1].position, without.samples[i - 1].position) << i;
      EXPECT_EQ(with.samples[i].position, without.samples[i].position) << i;
    }
  }
  EXPECT_EQ(with.samples.front().position, without.samples.front().position);
  EXPECT_EQ(with.samples.back().position, without.samples.back().position);
  EXPECT_EQ(with.goal_distance, without.goal_distance);
  EXPECT_GT(same, 2u);
  // A remembered outcome (the server's plan memo) makes the same trajectory again.
  const Trajectory again = replan(skill(), r, options, outcome_of(planned)).limited.trajectory;
  ASSERT_EQ(again.size(), with.size());
  for (std::size_t i = 0; i < with.size(); ++i) ASSERT_EQ(again.samples[i].position, with.samples[i].position) << i;
}

TEST(ObstaclePlan, PolicyAndHeldSizeAreChecked) {
  EXPECT_FALSE(obstacles_policy_best_effort(std::nullopt));
  EXPECT_TRUE(obstacles_policy_best_effort("best_effort"));
  EXPECT_THROW(obstacles_policy_best_effort("maybe"), InputError);
  EXPECT_FALSE(held_size_of("none", "held_size"));
  EXPECT_EQ(*held_size_of("0.1,0.05,0.02", "held_size"), Vec3(0.1, 0.05, 0.02));
  EXPECT_THROW(held_size_of("0.1,0.05", "held_size"), InputError);
  EXPECT_THROW(held_size_of("0.1,0.05,-1", "held_size"), InputError);
}

// Every plan steers, sizes and reports clearance with the robot's own gripper and held box
// (robot/held_grip.hpp), the held object as the request sizes it or nothing.
TEST(ObstaclePlan, ThePlansGripperIsTheRobotsHoldingTheRequestedObject) {
  ObstacleOptions options;
  ASSERT_TRUE(options.held_size);
  const GripperShape shape = gripper_shape_of(options);
  const GripperShape robots = robot::gripper_shape(robot::panda_description(), options.held_size);
  ASSERT_TRUE(shape.held && robots.held);
  EXPECT_TRUE(shape.held->pose.isApprox(robots.held->pose));
  EXPECT_TRUE(shape.held->half_extents.isApprox(robots.held->half_extents));
  EXPECT_EQ(shape.parts.size(), robots.parts.size());
  options.held_size.reset();
  EXPECT_FALSE(gripper_shape_of(options).held);
}

}  // namespace
}  // namespace mimic::plan
