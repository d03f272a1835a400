// The measure (docs/obstacles.md#the-paper-scene): the paper's scene, the cup moved to
// random places under the carry, for the paper's three start/goal pairs. Held here: the plain
// paths place the sponge in the paper scene (the grasp closes on it where a demonstrated hand
// closes as it lifts), and without the cup in the request the plain path hits the raised cup
// (counted; one run shows the contact); with it, every place is served (the plan keeps the
// margin), runs with no reflex, places the sponge, and the arm and the held sponge keep the
// margin: on the first places per pair in CI, on all 60 in the disabled full measure (its figures
// in the docs).
#include <gtest/gtest.h>

#include <algorithm>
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

// The paper's three new start/goal pairs.
const std::vector<std::pair<Vec3, Vec3>>& paper_pairs() {
  static const std::vector<std::pair<Vec3, Vec3>> pairs = {{{0.37, -0.34, 0.22}, {0.51, 0.11, 0.31}},
                                                           {{0.50, -0.25, 0.21}, {0.50, 0.19, 0.30}},
                                                           {{0.55, -0.34, 0.28}, {0.50, 0.28, 0.32}}};
  return pairs;
}

RolloutRequest request_for(const std::pair<Vec3, Vec3>& pair) {
  RolloutRequest r;
  r.start = pair.first;
  r.goal = pair.second;
  return r;
}

Trajectory plain_path(const std::pair<Vec3, Vec3>& pair) {
  return plan::plan_trajectory(paper_skill(), request_for(pair), robot::Robot::panda(), plan::PlanOptions{}).limited.trajectory;
}

// The paper scene for `t` with its cup at `cup`, the cup the only obstacle measured (the table,
// the stand and the box are still there to collide with).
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

// Whether the gripper keeps the cup's margin, as the planner measures it (plan::gripper_shape_of,
// avoidance::clearances), at the poses the task fixes: the start and the goal (open there), and
// where `plain` closes on the sponge and where it lets it go (holding it: the held box, every
// place the grasp can hold it). A cup within its margin there is on the task's places, not
// across the path: no path that picks the sponge up and puts it down there keeps it.
bool clear_at_the_tasks_poses(const Trajectory& plain, const Vec3& goal, const Obstacle& cup) {
  const GripperShape shape = plan::gripper_shape_of(plan::ObstacleOptions{});
  std::size_t close = 0, open = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    if (!close && plain.samples[i].gripper > 0.5) close = i;
    if (close && !open && plain.samples[i].gripper < 0.5) open = i;
  }
  TrajectorySample at_goal = plain.samples.back();
  at_goal.position = goal;  // where the planner's goal rule poses it
  for (const TrajectorySample& pose : {plain.samples.front(), plain.samples[close], plain.samples[open - 1], at_goal}) {
    Trajectory one;
    one.samples = {pose};
    if (avoidance::clearances(one, {cup}, shape)[0].distance < cup.margin) return false;
  }
  return true;
}

// `places` cups across the carry of `plain` (docs/obstacles.md#the-paper-scene): drawn under its
// middle 60 % of length, up to 3 cm off the path, and kept where the gripper keeps the cup's
// margin at the task's poses (clear_at_the_tasks_poses). The paper's cup on the table stays 7 cm or
// more below the carry of the three pairs everywhere (no path comes near it), so each cup stands
// raised, on a pedestal of its own width: its top 0 to 5 cm below the TCP where the path passes
// over it. The first n of a seed's places are the same whatever `places` is.
std::vector<Obstacle> cups_along(const Trajectory& plain, const Vec3& goal, int places, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::size_t close = 0, open = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    if (!close && plain.samples[i].gripper > 0.5) close = i;
    if (close && !open && plain.samples[i].gripper < 0.5) open = i;
  }
  EXPECT_GT(open, close);
  std::vector<double> along = {0};
  for (std::size_t i = close + 1; i <= open; ++i)
    along.push_back(along.back() + (plain.samples[i].position - plain.samples[i - 1].position).norm());
  std::vector<Obstacle> cups;
  for (int draws = 0; static_cast<int>(cups.size()) < places && draws < 20 * places; ++draws) {
    const double wanted = (0.2 + 0.6 * u(rng)) * along.back();
    std::size_t at = close;
    while (at - close + 1 < along.size() && along[at - close] < wanted) ++at;
    const Vec3 p = plain.samples[at].position;
    const double top = p.z() - 0.05 * u(rng);
    Obstacle o;
    o.name = "cup";
    o.shape = Obstacle::Shape::cylinder;
    o.centre = Vec3(p.x() + 0.06 * (u(rng) - 0.5), p.y() + 0.06 * (u(rng) - 0.5), 0.5 * top);
    o.radius = 0.04;
    o.half_height = 0.5 * top;
    if (clear_at_the_tasks_poses(plain, goal, o)) cups.push_back(o);
  }
  EXPECT_EQ(static_cast<int>(cups.size()), places);
  return cups;
}

// The grasp holds on the plain paths: each pair's sponge ends in the box, with no reflex. Before
// the sponge lay where the pads close on it, two of the three dropped it (pair 1 on the table
// mid-carry, its pads on the sponge's top edge; pair 3 never lifted it, its pads above it).
TEST(ObstacleScene, ThePapersPairsPlaceTheSpongeInThePaperScene) {
  for (const auto& pair : paper_pairs()) {
    const Trajectory plain = plain_path(pair);
    const sim::ExecutionReport run = sim::execute(plain, sim::paper_scene(plain), sim::ExecutionOptions{});
    EXPECT_FALSE(run.reflex) << (run.reflex ? run.reflex->name + ": " + run.reflex->detail : "");
    EXPECT_TRUE(run.success) << "start " << pair.first.transpose() << ": the sponge ended at " << run.payload_final.transpose();
  }
}

// Without the cup in the request the plain path hits it: counted over the measure's 60 places
// (every one of them, by the gripper's shape), and the first run in the simulator shows the contact.
TEST(ObstacleScene, ThePlainPathHitsTheCupMovedOntoIt) {
  int hits = 0, places = 0;
  bool shown = false;
  const GripperShape shape = plan::gripper_shape_of(plan::ObstacleOptions{});
  for (std::size_t k = 0; k < paper_pairs().size(); ++k) {
    const Trajectory plain = plain_path(paper_pairs()[k]);
    for (const Obstacle& cup : cups_along(plain, paper_pairs()[k].second, 20, 2009 + static_cast<unsigned>(k))) {
      ++places;
      const bool hit = avoidance::clearances(plain, {cup}, shape)[0].distance < 0;
      hits += hit;
      if (hit && !shown) {
        const sim::ExecutionReport run = sim::execute(plain, scene_with_cup(plain, cup), sim::ExecutionOptions{});
        EXPECT_TRUE(run.reflex || run.min_obstacle_distance <= 0.001 || run.min_payload_obstacle_distance <= 0.001)
            << run.min_obstacle_distance << " " << run.min_payload_obstacle_distance;
        shown = true;
      }
    }
  }
  std::printf("the plain path hits the cup at %d of %d places\n", hits, places);
  EXPECT_GT(hits, 0);
  EXPECT_TRUE(shown);
}

// The measure with the cup in the request: `places` cups per pair, each planned (the cup in the
// request) and run in the simulator. `strict`: every plan must also keep the margin (the issue's
// Done-when: docs/obstacles.md#the-paper-scene).
struct Tally {
  int places = 0, runs = 0, reflexes = 0, placed = 0, arm_clear = 0, sponge_clear = 0, scaled = 0, detoured = 0, steered = 0;
  double min_arm = 1e9, min_sponge = 1e9, max_factor = 1;
};

Tally cup_in_the_request(int places, bool strict) {
  const robot::Robot& panda = robot::Robot::panda();
  Tally n;
  for (std::size_t k = 0; k < paper_pairs().size(); ++k) {
    const RolloutRequest r = request_for(paper_pairs()[k]);
    const Trajectory plain = plain_path(paper_pairs()[k]);
    for (const Obstacle& o : cups_along(plain, paper_pairs()[k].second, places, 2009 + static_cast<unsigned>(k))) {
      plan::PlanOptions options;
      options.obstacles.obstacles = {o};
      const plan::PlannedTrajectory planned = plan::plan_trajectory(paper_skill(), r, panda, options);
      EXPECT_TRUE(planned.avoidance && planned.limited.feasibility.within_limits());
      if (!planned.avoidance) continue;
      ++n.places;
      const std::string where = "cup at " + std::to_string(o.centre.x()) + ", " + std::to_string(o.centre.y()) + ", " +
                                std::to_string(o.centre.z()) + " (plan clearance " +
                                std::to_string(planned.avoidance->clearances[0].distance) + " m, coupling " +
                                std::to_string(planned.avoidance->lambda) + ")";
      // A plan that keeps no margin is refused (422 under the default strict policy): not run.
      const bool clear = planned.avoidance->clear;
      if (strict) {
        EXPECT_TRUE(clear) << where;
      }
      if (!clear) continue;
      // At the goal as the plain path is (within the request's goal tolerance, as plain paths).
      EXPECT_TRUE(planned.limited.trajectory.reached_goal || !plain.reached_goal) << where << ": "
          << planned.limited.trajectory.goal_distance << " m from the goal";
      n.detoured += !planned.avoidance->detours.empty();
      n.steered += planned.avoidance->lambda > 0;
      const sim::ExecutionReport run = sim::execute(planned.limited.trajectory, scene_with_cup(planned.limited.trajectory, o),
                                                    sim::ExecutionOptions{});
      ++n.runs;
      n.reflexes += run.reflex.has_value();
      n.placed += run.success;
      n.arm_clear += run.min_obstacle_distance >= o.margin;
      n.sponge_clear += run.min_payload_obstacle_distance >= o.margin;
      n.scaled += planned.limited.scale.factor > 1;
      n.min_arm = std::min(n.min_arm, run.min_obstacle_distance);
      n.min_sponge = std::min(n.min_sponge, run.min_payload_obstacle_distance);
      n.max_factor = std::max(n.max_factor, planned.limited.scale.factor);
      // Every path served: one the simulated Panda follows with no reflex, the sponge ends in the
      // box, and the arm and the held sponge keep the margin the plan says they keep (the plan
      // holds the sponge wherever a grasp can: robot/held_grip.hpp).
      EXPECT_FALSE(run.reflex) << where << ": " << (run.reflex ? run.reflex->name + ": " + run.reflex->detail : "");
      EXPECT_TRUE(run.success) << where << ": the sponge ended at " << run.payload_final.transpose();
      EXPECT_GE(run.min_obstacle_distance, o.margin) << where;
      EXPECT_GE(run.min_payload_obstacle_distance, o.margin) << where;
    }
  }
  std::printf("%d places with the cup in the request: plans clear (served and run) %d (%d with detours, %d steered), time-scaled %d (at most %.2fx), reflexes %d, "
              "sponge placed %d, arm clear by the margin %d (closest %.1f mm), held sponge clear by the margin %d "
              "(closest %.1f mm)\n",
              n.places, n.runs, n.detoured, n.steered, n.scaled, n.max_factor, n.reflexes, n.placed, n.arm_clear, n.min_arm * 1e3, n.sponge_clear,
              n.min_sponge * 1e3);
  return n;
}

// The Done-when with the cup in the request, at the first 5 of the measure's 20 places
// per pair (2 under the sanitizer, ~5x slower; the whole measure is the disabled test below,
// ~40 s): every place is served (a plan that keeps the margin: what a strict server serves, by
// a detour over or beside the cup where the plain path does not keep it), runs with no reflex,
// puts the sponge in the box, and the arm and the held sponge keep the margin.
TEST(ObstacleScene, TheCupInTheRequestIsPassedAndTheSpongePlaced) {
#ifdef MIMIC_SANITIZED
  const int places = 2;
#else
  const int places = 5;
#endif
  const Tally n = cup_in_the_request(places, true);
  EXPECT_EQ(n.places, 3 * places);
  EXPECT_EQ(n.runs, n.places);
  EXPECT_EQ(n.placed, n.runs);
}

// The full Done-when, the 20 places per pair (the test_sim_obstacles binary with
// --gtest_also_run_disabled_tests, ~40 s: disabled for the CI's time, the test above holds the
// same on its first places; docs/obstacles.md has the figures): every one of the 60 plans keeps
// the margin, and each runs with no reflex, the sponge placed, the arm and the held sponge clear
// by the margin.
TEST(ObstacleScene, DISABLED_TheCupMovedAlongThePathIsClearedAndTheSpongePlaced) {
  const Tally n = cup_in_the_request(20, true);
  EXPECT_EQ(n.places, 60);
  EXPECT_EQ(n.runs, n.places);
  EXPECT_EQ(n.placed, n.runs);
}

}  // namespace
}  // namespace mimic
