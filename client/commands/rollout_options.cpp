#include "client/commands/rollout_options.hpp"

#include <algorithm>
#include <charconv>

#include "client/cli_values.hpp"
#include "client/http/http_client.hpp"
#include "client/files.hpp"
#include "core/error.hpp"
#include "core/json/json_obstacle.hpp"

namespace mimic::cli {
namespace {
// The shortest text that reads back as `v` (std::to_string's six decimals sent 1e-7 as 0).
std::string query_number(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
}  // namespace

void add_rollout_options(CLI::App* cmd, RolloutOptions& o, PointsNeeded needed, bool with_space) {
  const bool with_a_skill = needed == PointsNeeded::with_a_skill;
  auto* start = cmd->add_option("--start", o.start, with_a_skill ? "Start position x,y,z (m), with a skill" : "Start position x,y,z (m)");
  if (!with_a_skill) start->required();
  auto* goal = cmd->add_option("--goal", o.goal, needed == PointsNeeded::start ? "Goal position x,y,z (m); default the demo's goal"
                                                 : with_a_skill                ? "Goal position x,y,z (m), with a skill"
                                                                               : "Goal position x,y,z (m)");
  if (needed == PointsNeeded::start_and_goal) goal->required();
  cmd->add_option("--start-velocity", o.start_velocity,
                  "Velocity at the start vx,vy,vz (m/s; default at rest): replanning from a moving state");
  cmd->add_option("--start-orientation", o.start_orientation, "Start orientation w,x,y,z");
  cmd->add_option("--goal-orientation", o.goal_orientation, "Goal orientation w,x,y,z (orientation=dmp or euler)");
  cmd->add_option("--duration,--tau", o.duration, "Duration tau in seconds; default the demo's");
  cmd->add_option("--dt", o.dt, "Output sample spacing in seconds (default 0.01)");
  cmd->add_option("--goal-tolerance", o.goal_tolerance, "Stop at tau when this close, else settle, m (default 0.001)");
  cmd->add_option("--max-overtime", o.max_overtime, "Settle past tau for at most this many tau (default 0.1)");
  cmd->add_flag("--stop-at-tau", o.stop_at_tau, "Stop at t = tau even if the goal is not reached");
  cmd->add_option("--start-time", o.start_time,
                  "Begin this many seconds into the movement, from --start (ROS dmp's t_0: replanning mid-motion)");
  cmd->add_option("--segment", o.segment, "Only this many seconds of trajectory from the start time (ROS dmp's seg_length)");
  cmd->add_option("--limits", o.limits, "panda: within the Panda's limits, time-scaled where needed (the default); none: the raw DMP")
      ->check(CLI::IsMember({"panda", "none"}));
  cmd->add_option("--time-scaling", o.time_scaling, "on (the default) or off: refuse a trajectory past a limit instead of slowing it")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--obstacles", o.obstacles,
                  "A JSON file of obstacles in the base frame (spheres, boxes, vertical cylinders, each with a margin): "
                  "the path is steered around them, or refused naming the one it cannot clear (docs/obstacles.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--obstacles-policy", o.obstacles_policy, "strict (the default: refuse a path that keeps no margin) or best_effort")
      ->check(CLI::IsMember({"strict", "best_effort"}));
  cmd->add_option("--held-size", o.held_size, "sx,sy,sz (m): the object held while closed, which must clear too (default the paper's sponge); none");
  if (with_space)
    cmd->add_option("--space", o.space, "cartesian (the default) or joint: joint positions, velocities, accelerations (ROS JointTrajectory)")
        ->check(CLI::IsMember({"cartesian", "joint"}));
}

std::vector<Obstacle> obstacles_of(const RolloutOptions& o) {
  if (o.obstacles.empty()) return {};
  const nlohmann::json j = read_json_file(o.obstacles, "--obstacles");
  try {
    return obstacles_from_json(j, "obstacles");
  } catch (const InputError& e) {
    throw InputError("--obstacles", e.field() + " " + e.reason());
  }
}

plan::PlanOptions plan_options(const RolloutOptions& o) {
  std::vector<Obstacle> obstacles = obstacles_of(o);
  try {
    plan::PlanOptions p = plan::plan_options(o.limits.empty() ? std::nullopt : std::optional<std::string>(o.limits),
                                             o.time_scaling.empty() ? std::nullopt : std::optional<std::string>(o.time_scaling),
                                             robot::Robot::panda());
    p.obstacles.obstacles = std::move(obstacles);
    p.obstacles.best_effort = plan::obstacles_policy_best_effort(o.obstacles_policy.empty() ? std::nullopt : std::optional<std::string>(o.obstacles_policy));
    if (!o.held_size.empty()) p.obstacles.held_size = plan::held_size_of(o.held_size, "held_size");
    return p;
  } catch (const InputError& e) {
    std::string option = "--" + e.field();
    std::replace(option.begin(), option.end(), '_', '-');
    throw InputError(option, e.reason());
  }
}

RolloutRequest rollout_request(const RolloutOptions& o) {
  RolloutRequest req;
  req.start = parse_point(o.start, "--start");
  if (!o.goal.empty()) req.goal = parse_point(o.goal, "--goal");
  if (!o.start_velocity.empty()) req.start_velocity = parse_point(o.start_velocity, "--start-velocity");
  if (!o.start_orientation.empty()) req.start_orientation = parse_quaternion(o.start_orientation, "--start-orientation");
  if (!o.goal_orientation.empty()) req.goal_orientation = parse_quaternion(o.goal_orientation, "--goal-orientation");
  req.duration = o.duration;
  if (o.dt) req.dt = *o.dt;
  if (o.goal_tolerance) req.goal_tolerance = *o.goal_tolerance;
  if (o.max_overtime) req.max_overtime = *o.max_overtime;
  req.continue_past_tau = !o.stop_at_tau;
  if (o.start_time) req.start_time = *o.start_time;
  req.segment = o.segment;
  return req;
}

std::string rollout_query(const RolloutOptions& o) {
  std::string q;
  auto text = [&q](const char* name, const std::string& v) {
    if (!v.empty()) q += std::string("&") + name + "=" + url_encode(v);
  };
  auto number = [&q](const char* name, const std::optional<double>& v) {
    if (v) q += std::string("&") + name + "=" + query_number(*v);
  };
  text("start_velocity", o.start_velocity);
  text("start_orientation", o.start_orientation);
  text("goal_orientation", o.goal_orientation);
  number("duration", o.duration);
  number("dt", o.dt);
  number("goal_tolerance", o.goal_tolerance);
  number("max_overtime", o.max_overtime);
  number("start_time", o.start_time);
  number("segment", o.segment);
  if (o.stop_at_tau) q += "&continue_past_tau=false";
  text("limits", o.limits);
  text("time_scaling", o.time_scaling);
  text("space", o.space);
  if (!o.obstacles.empty()) text("obstacles", obstacles_to_json(obstacles_of(o)).dump());
  text("obstacles_policy", o.obstacles_policy);
  text("held_size", o.held_size);
  return q;
}

}  // namespace mimic::cli
