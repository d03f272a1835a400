// 01: learn a skill from one demonstration, then roll it out somewhere else.
//
//   01_learn_and_rollout examples/pick-and-place.csv
//
// The two halves of Mimic's core, as Pinocchio splits Model and Data: a Skill (learned once,
// immutable) is compiled into a SkillModel (tables for fast rollouts, shareable between threads),
// and each rollout keeps its own scratch state.
#include <cstdio>
#include <fstream>

#include "learn/dmp/rollout.hpp"
#include "learn/features/learn_from.hpp"
#include "core/csv/demonstration_csv.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DEMO.csv\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {  // the reader would see an empty demo and say only that
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 1;
  }
  const mimic::Demonstration demo = mimic::read_demonstration_csv(in);  // t, x, y, z, quaternion, grip

  // Default parameters (30 bases, K = 156.25, critically damped, scaled formulation). A CSV is
  // learned as given: the mean filter is for camera noise in hand tracks.
  const mimic::Skill skill = mimic::learn_from_trajectory(demo, mimic::LearnParams{});
  std::printf("learned from %zu samples: tau %.3f s, reproduction error rms %.2f mm (max %.2f mm)\n",
              skill.demo_samples, skill.tau, skill.quality.reproduction_rmse * 1e3,
              skill.quality.reproduction_max * 1e3);

  // A new start and goal: 10 cm further along y, 5 cm closer in x. The scaled formulation
  // rotates and stretches the demo's shape onto the new start -> goal vector.
  const mimic::SkillModel model(skill);
  mimic::RolloutRequest request;
  request.start = skill.start + mimic::Vec3(-0.05, 0.10, 0.0);
  request.goal = skill.goal + mimic::Vec3(-0.05, 0.10, 0.0);
  const mimic::Trajectory traj = mimic::rollout(model, request);  // samples every request.dt = 10 ms

  const mimic::Vec3& end = traj.samples.back().position;
  std::printf("rollout: %zu samples over %.3f s\n", traj.size(), traj.samples.back().t);
  std::printf("start  (%.3f, %.3f, %.3f)\ngoal   (%.3f, %.3f, %.3f)\n", request.start->x(), request.start->y(),
              request.start->z(), request.goal->x(), request.goal->y(), request.goal->z());
  std::printf("end at (%.3f, %.3f, %.3f): %.3f mm from the goal, %s\n", end.x(), end.y(), end.z(),
              traj.goal_distance * 1e3, traj.reached_goal ? "reached" : "NOT reached");
  return traj.reached_goal ? 0 : 1;
}
