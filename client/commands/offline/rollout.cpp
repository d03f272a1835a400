// mimic rollout skill.json --start x,y,z [--goal x,y,z] [...] [-o out.csv|out.json]
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

#include "client/commands/commands.hpp"
#include "client/output.hpp"
#include "client/commands/rollout_options.hpp"
#include "client/files.hpp"
#include "core/error.hpp"
#include "client/limits_summary.hpp"
#include "core/json/json_codec.hpp"
#include "core/csv/trajectory_writer.hpp"
#include "learn/dmp/rollout.hpp"
#include "plan/joint_trajectory.hpp"
#include "plan/limits_json.hpp"

namespace mimic::cli {
namespace {

struct Options {
  std::string skill, output, format;
  RolloutOptions rollout;
};

Skill load_skill(const std::string& path) {
  const Json j = read_json_file(path, path);
  try {
    return skill_from_json(j);
  } catch (const InputError& e) {
    throw InputError(path, "is not a skill: " + std::string(e.what()));
  }
}

void run(const Options& o) {
  const bool to_stdout = o.output.empty() || o.output == "-";
  if (json_output() && to_stdout)
    throw InputError("--json", "prints a summary on stdout: give the trajectory a file with -o");
  const SkillModel model(load_skill(o.skill));
  const RolloutRequest req = rollout_request(o.rollout);
  const plan::PlanOptions options = plan_options(o.rollout);
  const robot::Robot& robot = robot::Robot::panda();
  // Within the Panda's limits by default, as mimicd serves it (docs/robot.md).
  plan::PlannedTrajectory planned;
  std::optional<plan::JointTrajectory> joints;
  try {
    planned = plan::plan_trajectory(model, req, robot, options);
    if (o.rollout.space == "joint") joints = plan::joint_trajectory(robot, planned);
  } catch (const InputError& e) {
    std::string option = "--" + e.field();  // request fields are the option names
    std::replace(option.begin(), option.end(), '_', '-');
    throw InputError(option, e.reason());
  }
  const Trajectory& traj = planned.limited.trajectory;
  std::string format = o.format;
  if (format.empty()) format = o.output.ends_with(".json") ? "json" : "csv";
  std::string members, text;
  plan::append_limits_members(members, robot, planned);
  if (planned.avoidance) {  // as mimicd answers: refused where no margin is kept, unless best_effort
    if (const auto refusal = plan::obstacle_refusal(*planned.avoidance, options.obstacles))
      throw InputError("--obstacles", refusal->field + ": " + refusal->message);
    plan::append_obstacles_members(members, *planned.avoidance, options.obstacles);
  }
  if (joints && format == "json") plan::write_joint_trajectory_json(*joints, members, text, NumberFormat::full());
  else if (joints) plan::write_joint_trajectory_csv(*joints, text, NumberFormat::full());
  else if (format == "json") write_trajectory_json(traj, text, NumberFormat::full(), members);
  else text = trajectory_to_csv(traj);
  members[0] = '{';
  members += '}';
  const Json limits = Json::parse(members);
  if (to_stdout)
    std::cout << text;
  else
    write_file_atomically(o.output, text);
  if (json_output()) {
    Json summary = {{"trajectory", o.output}, {"samples", traj.size()}, {"duration", traj.samples.back().t},
                    {"tau", req.duration.value_or(model.skill().tau)}, {"goal_distance", traj.goal_distance},
                    {"reached_goal", traj.reached_goal}};
    summary.update(limits);
    return print_json(summary);
  }
  std::fprintf(stderr, "%zu samples over %.3f s (tau %.3f s), final distance to goal %.4f mm%s\n", traj.size(),
               traj.samples.back().t, req.duration.value_or(model.skill().tau), traj.goal_distance * 1000,
               traj.reached_goal ? "" : " (goal tolerance not reached after settling)");
  std::fprintf(stderr, "%s\n", limits_summary(limits).c_str());
}

}  // namespace

void add_rollout(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("rollout", "Generate a trajectory from a skill for a new start/goal");
  cmd->add_option("skill", o->skill, "Skill file (JSON) from mimic learn")->required();
  add_rollout_options(cmd, o->rollout, PointsNeeded::start, true);
  cmd->add_option("-o,--output", o->output, "Output file (.csv or .json); default CSV on stdout");
  cmd->add_option("--format", o->format, "csv or json (default from the file name)")
      ->check(CLI::IsMember({"csv", "json"}));
  cmd->callback([o] { run(*o); });
}

}  // namespace mimic::cli
