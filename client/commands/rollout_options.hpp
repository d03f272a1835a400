#pragma once
// The options of a rollout, shared by `mimic rollout` (offline, a skill file) and `mimic
// trajectory` (from mimicd): one set of names, help texts and checks, read into a RolloutRequest
// offline or into the trajectory query the server reads (docs/api.md, the same names).
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/obstacles/obstacle.hpp"
#include "learn/dmp/rollout.hpp"
#include "plan/limited_rollout.hpp"

namespace mimic::cli {

struct RolloutOptions {
  std::string start, goal, start_velocity, start_orientation, goal_orientation;
  std::optional<double> duration, dt, goal_tolerance, max_overtime, start_time, segment;
  bool stop_at_tau = false;
  // The robot's limits (docs/robot.md): --limits panda|none, --time-scaling on|off, --space
  // cartesian|joint; empty: the defaults (within the Panda's limits, time-scaled, Cartesian).
  std::string limits, time_scaling, space;
  // Obstacles (docs/obstacles.md): --obstacles FILE (a JSON array, schema/obstacles.schema.json),
  // --obstacles-policy strict|best_effort, --held-size sx,sy,sz|none; empty: none, strict, the sponge.
  std::string obstacles, obstacles_policy, held_size;
};

// The obstacles of --obstacles (empty: none); an error names the option.
std::vector<Obstacle> obstacles_of(const RolloutOptions& o);

// Which of --start and --goal a command requires: `mimic rollout` the start (the goal defaults to
// the demo's), `mimic trajectory` both, `mimic execute` both with a skill and none with a file
// (it checks that itself).
enum class PointsNeeded { start, start_and_goal, with_a_skill };

// --start, --goal (as `needed` says), --start-velocity, --start-orientation, --goal-orientation,
// --duration (or --tau), --dt, --goal-tolerance, --max-overtime, --stop-at-tau; --limits and
// --time-scaling; --space where the command can write joint trajectories (with_space).
void add_rollout_options(CLI::App* cmd, RolloutOptions& o, PointsNeeded needed, bool with_space = false);

// Offline: the request, each value checked and an error naming the option.
RolloutRequest rollout_request(const RolloutOptions& o);
// Offline: --limits and --time-scaling as the planner takes them (an error names the option).
plan::PlanOptions plan_options(const RolloutOptions& o);

// From mimicd: the query parameters after start and goal ("&start_velocity=...&dt=..."), only
// those given; the server checks them and names the parameter.
std::string rollout_query(const RolloutOptions& o);

}  // namespace mimic::cli
