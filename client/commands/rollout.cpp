// mimic rollout skill.json --start x,y,z [--goal x,y,z] [...] [-o out.csv|out.json]
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

#include "client/cli_values.hpp"
#include "client/commands/commands.hpp"
#include "client/files.hpp"
#include "core/error.hpp"
#include "core/json_codec.hpp"
#include "learn/dmp/rollout.hpp"

namespace mimic::cli {
namespace {

struct RolloutOptions {
  std::string skill, output, format;
  std::string start, goal, start_velocity, start_orientation, goal_orientation;
  std::optional<double> duration, dt, goal_tolerance, max_overtime;
  bool stop_at_tau = false;
};

Skill load_skill(const std::string& path) {
  const Json j = read_json_file(path, path);
  try {
    return skill_from_json(j);
  } catch (const InputError& e) {
    throw InputError(path, "is not a skill: " + std::string(e.what()));
  }
}

void run(const RolloutOptions& o) {
  const SkillModel model(load_skill(o.skill));
  RolloutRequest req;
  req.start = parse_point(o.start, "--start");
  if (!o.goal.empty()) req.goal = parse_point(o.goal, "--goal");
  if (!o.start_velocity.empty()) req.start_velocity = parse_point(o.start_velocity, "--start-velocity");
  if (!o.start_orientation.empty())
    req.start_orientation = parse_quaternion(o.start_orientation, "--start-orientation");
  if (!o.goal_orientation.empty())
    req.goal_orientation = parse_quaternion(o.goal_orientation, "--goal-orientation");
  req.duration = o.duration;
  if (o.dt) req.dt = *o.dt;
  if (o.goal_tolerance) req.goal_tolerance = *o.goal_tolerance;
  if (o.max_overtime) req.max_overtime = *o.max_overtime;
  req.continue_past_tau = !o.stop_at_tau;
  Trajectory traj;
  try {
    traj = rollout(model, req);
  } catch (const InputError& e) {
    std::string option = "--" + e.field();  // request fields are the option names
    std::replace(option.begin(), option.end(), '_', '-');
    throw InputError(option, e.reason());
  }
  std::string format = o.format;
  if (format.empty()) format = o.output.ends_with(".json") ? "json" : "csv";
  const std::string text = format == "json" ? to_json(traj).dump() + "\n" : trajectory_to_csv(traj);
  if (o.output.empty() || o.output == "-")
    std::cout << text;
  else
    write_file_atomically(o.output, text);
  std::fprintf(stderr, "%zu samples over %.3f s (tau %.3f s), final distance to goal %.4f mm%s\n", traj.size(),
               traj.samples.back().t, req.duration.value_or(model.skill().tau), traj.goal_distance * 1000,
               traj.reached_goal ? "" : " (goal tolerance not reached after settling)");
}

}  // namespace

void add_rollout(CLI::App& app) {
  auto o = std::make_shared<RolloutOptions>();
  CLI::App* cmd = app.add_subcommand("rollout", "Generate a trajectory from a skill for a new start/goal");
  cmd->add_option("skill", o->skill, "Skill file (JSON) from mimic learn")->required();
  cmd->add_option("--start", o->start, "Start position x,y,z (m)")->required();
  cmd->add_option("--goal", o->goal, "Goal position x,y,z (m); default the demo's goal");
  cmd->add_option("--start-velocity", o->start_velocity, "Velocity at the start vx,vy,vz (m/s; default at rest): replanning from a moving state");
  cmd->add_option("--start-orientation", o->start_orientation, "Start orientation w,x,y,z");
  cmd->add_option("--goal-orientation", o->goal_orientation, "Goal orientation w,x,y,z (orientation=dmp or euler)");
  cmd->add_option("--duration", o->duration, "Duration tau in seconds; default the demo's");
  cmd->add_option("--dt", o->dt, "Output sample spacing in seconds (default 0.01)");
  cmd->add_option("--goal-tolerance", o->goal_tolerance, "Stop at tau when this close, else settle, m (default 0.001)");
  cmd->add_option("--max-overtime", o->max_overtime, "Settle past tau for at most this many tau (default 0.1)");
  cmd->add_flag("--stop-at-tau", o->stop_at_tau, "Stop at t = tau even if the goal is not reached");
  cmd->add_option("-o,--output", o->output, "Output file (.csv or .json); default CSV on stdout");
  cmd->add_option("--format", o->format, "csv or json (default from the file name)")
      ->check(CLI::IsMember({"csv", "json"}));
  cmd->callback([o] { run(*o); });
}

}  // namespace mimic::cli
