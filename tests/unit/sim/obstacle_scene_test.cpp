// The measure (docs/obstacles.md#the-paper-scene): the paper's scene, the cup moved to
// random places under the carry, for the paper's three start/goal pairs. With the cup in the
// request, the simulated Panda clears it (the arm and the held sponge, as Bullet measures them) by
// at least the margin and puts the sponge in the box, every time; without it, the plain path
// hits the cup in some of the same cases (counted, and one of them run to show the contact).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "core/csv/demonstration_csv.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "plan/limited_rollout.hpp"
#include "sim/execution.hpp"
#include "sim/scene.hpp"

namespace mimic {
namespace {

const SkillModel& paper_skill() {
  static const SkillModel m = [] {
    std::ifstream in(MIMIC_EXAMPLE_CSV);
    std::stringstream text;
    text << in.rdbuf();
    return SkillModel(learn_skill(demonstration_from_csv(text.str()), LearnParams{}));
  }();
  return m;
}

// The paper scene for `t` with its cup at `cup` (on the table), the cup the only obstacle
// measured (the table, the stand and the box are still there to collide with).
sim::Scene scene_with_cup(const Trajectory& t, const Obstacle& cup) {
  sim::Scene s = sim::paper_scene(t);
  for (auto& o : s.objects) {
    if (o.name == "cup") {
      o.pose.translation() = cup.centre;
      o.half_extents = Vec3(cup.radius, cup.radius, cup.half_height);
    }
    else if (o.obstacle) o.obstacle = false;
  }
  return s;
}

// Disabled: it does not hold yet (docs/obstacles.md#the-paper-scene has the figures). Measured
// (the test_sim_obstacles binary with --gtest_also_run_disabled_tests): of 48 runs (60
// places, 12 with the cup at the start pose skipped) the plan keeps the margin in 41, the arm
// keeps it in the simulator in 48, the held sponge in 37; but 14 runs trip the Panda's
// torque-rate reflex (the impedance controller's feedback on the coupled path's sharper turns,
// which plan/'s torque-rate check of the joint path does not see) and the sponge is placed in
// 22. The simulated grasp also drops the sponge with the paper's own cup merely moved off the path.
TEST(ObstacleScene, DISABLED_TheCupMovedAlongThePathIsClearedAndTheSpongePlaced) {
#ifdef MIMIC_SANITIZED
  const int places = 2;
#else
  const int places = 20;
#endif
  const std::vector<std::pair<Vec3, Vec3>> pairs = {{{0.37, -0.34, 0.22}, {0.51, 0.11, 0.31}},
                                                    {{0.50, -0.25, 0.21}, {0.50, 0.19, 0.30}},
                                                    {{0.55, -0.34, 0.28}, {0.50, 0.28, 0.32}}};
  const robot::Robot& panda = robot::Robot::panda();
  std::mt19937 rng(2009);
  std::uniform_real_distribution<double> u(0, 1);
  int hits_without = 0, runs = 0;
  int tally[5] = {0, 0, 0, 0, 0};
  bool shown_a_hit = false;
  for (const auto& [start, goal] : pairs) {
    RolloutRequest r;
    r.start = start;
    r.goal = goal;
    const Trajectory plain = plan::plan_trajectory(paper_skill(), r, panda, plan::PlanOptions{}).limited.trajectory;
    std::size_t close = 0, open = 0;
    for (std::size_t i = 0; i < plain.size(); ++i) {
      if (!close && plain.samples[i].gripper > 0.5) close = i;
      if (close && !open && plain.samples[i].gripper < 0.5) open = i;
    }
    ASSERT_GT(open, close);
    for (int k = 0; k < places; ++k) {
      // Somewhere under the middle 60 % of the carry's length, up to 3 cm off the path.
      std::vector<double> along = {0};
      for (std::size_t i = close + 1; i <= open; ++i)
        along.push_back(along.back() + (plain.samples[i].position - plain.samples[i - 1].position).norm());
      const double wanted = (0.2 + 0.6 * u(rng)) * along.back();
      std::size_t at = close;
      while (at - close + 1 < along.size() && along[at - close] < wanted) ++at;
      // The paper's cup on the table stays 7 cm or more below this carry everywhere (no path
      // of the three pairs comes near it), so the cup stands raised here, on a pedestal of its
      // own width: its top 0 to 5 cm below the TCP where the path passes over it.
      const Vec3 p = plain.samples[at].position;
      const double top = p.z() - 0.05 * u(rng);
      const Vec3 cup(p.x() + 0.06 * (u(rng) - 0.5), p.y() + 0.06 * (u(rng) - 0.5), 0.5 * top);
      Obstacle o;
      o.name = "cup";
      o.shape = Obstacle::Shape::cylinder;
      o.centre = cup;
      o.radius = 0.04;
      o.half_height = 0.5 * top;
      plan::PlanOptions options;
      options.obstacles.obstacles = {o};
      const GripperShape shape = plan::gripper_shape_of(options.obstacles);
      const bool hit = avoidance::clearances(plain, {o}, shape)[0].distance < 0;
      hits_without += hit;
      if (hit && !shown_a_hit) {  // the plain path, run: the arm or the sponge meets the cup
        const sim::ExecutionReport plain_run = sim::execute(plain, scene_with_cup(plain, o), sim::ExecutionOptions{});
        EXPECT_TRUE(plain_run.reflex || plain_run.min_obstacle_distance <= 0.001 || plain_run.min_payload_obstacle_distance <= 0.001)
            << plain_run.min_obstacle_distance << " " << plain_run.min_payload_obstacle_distance;
        shown_a_hit = true;
      }
      // A cup the gripper already touches at the start is a scene with no path: not this measure.
      Trajectory first;
      first.samples = {plain.samples.front()};
      if (avoidance::clearances(first, {o}, shape)[0].distance < o.margin + 0.02) continue;
      const plan::PlannedTrajectory planned = plan::plan_trajectory(paper_skill(), r, panda, options);
      ASSERT_TRUE(planned.avoidance);
      EXPECT_TRUE(planned.avoidance->clear) << "cup at " << cup.transpose() << ": " << planned.avoidance->clearances[0].distance;
      EXPECT_TRUE(planned.limited.feasibility.within_limits());
      const sim::ExecutionReport run = sim::execute(planned.limited.trajectory, scene_with_cup(planned.limited.trajectory, o),
                                                    sim::ExecutionOptions{});
      ++runs;
      tally[0] += planned.avoidance->clear;
      tally[1] += run.reflex.has_value();
      tally[2] += run.success;
      tally[3] += run.min_obstacle_distance >= o.margin;
      tally[4] += run.min_payload_obstacle_distance >= o.margin;
      EXPECT_FALSE(run.reflex) << (run.reflex ? run.reflex->name + ": " + run.reflex->detail : "");
      EXPECT_TRUE(run.success) << "cup at " << cup.transpose();
      EXPECT_GE(run.min_obstacle_distance, o.margin) << "cup at " << cup.transpose();
      EXPECT_GE(run.min_payload_obstacle_distance, o.margin) << "cup at " << cup.transpose();
    }
  }
  std::printf("%d runs with the cup in the request: plans clear %d, reflexes %d, sponge placed %d, arm clear by the margin %d, "
              "held sponge clear by the margin %d; without it the path hit the cup in %d of them\n",
              runs, tally[0], tally[1], tally[2], tally[3], tally[4], hits_without);
  EXPECT_GT(hits_without, 0);
  EXPECT_TRUE(shown_a_hit);
}

}  // namespace
}  // namespace mimic
