// 04: execute a rolled-out skill on the simulated Franka Emika Panda.
//
//   04_simulate examples/pick-and-place.csv
//
// The trajectory a robot executes is a rollout made within its limits (plan::plan_trajectory:
// eased ends, time-scaled where needed; what mimicd serves). sim::execute() moves the arm to its
// start, follows it at 1 kHz under Cartesian impedance control in Bullet, drives the gripper
// from the trajectory's gripper channel, stops with a reflex where a Panda would, and reports
// tracking and the task.
#include <cstdio>
#include <fstream>

#include "learn/features/learn_from.hpp"
#include "plan/limited_rollout.hpp"
#include "core/csv/demonstration_csv.hpp"
#include "sim/execution.hpp"
#include "sim/scene.hpp"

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
  const mimic::Skill skill = mimic::learn_from_trajectory(mimic::read_demonstration_csv(in), mimic::LearnParams{});
  const mimic::SkillModel model(skill);

  // Place it 5 cm further to the robot's right than the demonstration did.
  mimic::RolloutRequest request;
  request.goal = skill.goal + mimic::Vec3(0.0, -0.05, 0.0);
  const mimic::plan::PlannedTrajectory planned =
      mimic::plan::plan_trajectory(model, request, mimic::robot::Robot::panda(), mimic::plan::PlanOptions{});
  const mimic::Trajectory& traj = planned.limited.trajectory;
  std::printf("within the Panda's limits: %s, time scale %.2f\n", planned.limited.feasibility.within_limits() ? "yes" : "no",
              planned.limited.scale.factor);

  // The paper's task, built around the trajectory: a sponge where the gripper closes, a cup
  // under the carry, a sloped box where it opens. Success: the sponge ends inside the box.
  const mimic::sim::Scene scene = mimic::sim::paper_scene(traj);
  const mimic::sim::ExecutionReport r = mimic::sim::execute(traj, scene, mimic::sim::ExecutionOptions{});

  std::printf("followed %.2f s of trajectory (%.2f s simulated in %.2f s)\n", r.duration, r.simulated_time,
              r.wall_time);
  std::printf("tracking: position rms %.2f mm, max %.2f mm; orientation rms %.2f deg\n", r.position_rms * 1e3,
              r.position_max * 1e3, r.orientation_rms * 57.29577951308232);
  std::printf("final position error %.2f mm; closest to an obstacle %.1f mm\n", r.final_position_error * 1e3,
              r.min_obstacle_distance * 1e3);
  if (r.reflex) std::printf("reflex: %s at t = %.3f s (%s)\n", r.reflex->name.c_str(), r.reflex->t, r.reflex->detail.c_str());
  std::printf("task: %s (sponge at %.3f, %.3f, %.3f)\n", r.success ? "success" : "FAILED", r.payload_final.x(),
              r.payload_final.y(), r.payload_final.z());
  return r.success ? 0 : 1;
}
