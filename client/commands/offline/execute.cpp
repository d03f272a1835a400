// mimic execute: a trajectory (from mimicd, or a file) on the simulated Panda in Bullet, under
// Cartesian impedance control, in the paper's scene or a scene file; reports tracking and the task.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "client/cli_values.hpp"
#include "client/commands/commands.hpp"
#include "client/output.hpp"
#include "client/commands/rollout_options.hpp"
#include "client/commands/server/grpc_trajectory.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/demo_overlay.hpp"
#include "client/files.hpp"
#include "client/limits_summary.hpp"
#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "plan/limits_json.hpp"
#include "sim/scene_obstacles.hpp"
#include "sim/execution.hpp"
#include "sim/execution_output.hpp"
#include "sim/scene.hpp"

namespace mimic::cli {

namespace {

struct Options {
  std::string ref, trajectory_file, scene = "paper", write_scene, law = "tracking";
  std::string log_file, plot_file, report_file, demo_file;
  sim::ExecutionOptions run;
  RolloutOptions rollout;  // with a skill: the trajectory's query, as `mimic trajectory` sends it
};

// How much slower than asked a served trajectory runs, as every face says it (the factor and the
// limit that set it; null: unscaled or not from mimicd).
Json scaling_of(const Json& doc) {
  if (!doc.contains("time_scaling")) return nullptr;
  const Json& s = doc["time_scaling"];
  return {{"factor", s.value("factor", 1.0)}, {"binding_limit", s.value("binding_limit", Json(nullptr))}};
}

struct Fetched {
  Trajectory trajectory;
  Json time_scaling;  // as served (null for a file)
};

Fetched fetch(const Options& o, const ServerOptions& server) {
  if (!o.trajectory_file.empty()) {
    if (!o.ref.empty()) throw InputError("--trajectory", "give a skill or a trajectory file, not both");
    if (!o.rollout.start.empty() || !o.rollout.goal.empty() || !rollout_query(o.rollout).empty())
      throw InputError("--trajectory", "is executed as it is: the rollout options (--start, --goal, --tau, ...) are for a skill");
    if (o.trajectory_file.ends_with(".csv")) return {trajectory_from_csv(read_file(o.trajectory_file)), nullptr};
    const Json doc = read_json_file(o.trajectory_file, "--trajectory");
    return {trajectory_from_json(doc), scaling_of(doc)};
  }
  if (o.ref.empty()) throw InputError("skill", "give LIB/SKILL with --start and --goal, or --trajectory FILE");
  if (o.rollout.start.empty() || o.rollout.goal.empty()) throw InputError("--start", "a skill needs --start and --goal");
  const SkillRef r = parse_skill_ref(o.ref, true);
  parse_point(o.rollout.start, "--start");
  parse_point(o.rollout.goal, "--goal");
  if (is_grpc_url(server.url)) {  // the setpoints streamed over gRPC
    StreamedTrajectory streamed = stream_trajectory(server, r, o.rollout);
    Json scaling = {{"factor", streamed.time_scale}};
    scaling["binding_limit"] = streamed.binding_limit.empty() ? Json(nullptr) : Json(streamed.binding_limit);
    return {std::move(streamed.trajectory), scaling};
  }
  HttpClient c = server.client();
  // Every double as served (precision=full): the run is the same whichever face it came through.
  const std::string target = r.trajectory_query(o.rollout.start, o.rollout.goal, "json") + rollout_query(o.rollout) + "&precision=full";
  const Json doc = HttpClient::expect_ok(c.request("GET", target)).json();
  return {trajectory_from_json(doc), scaling_of(doc)};
}

// The scene, with the request's obstacles in it (--obstacles: the ones the trajectory was
// steered around are there to collide with, and the report's clearance is theirs too).
std::optional<sim::Scene> load_scene(const Options& o, const Trajectory& t) {
  const std::vector<Obstacle> obstacles = obstacles_of(o.rollout);
  std::optional<sim::Scene> scene;
  if (o.scene == "paper") scene = sim::paper_scene(t);
  else if (o.scene != "none") scene = sim::scene_from_json(read_json_file(o.scene, "--scene"));
  if (obstacles.empty()) return scene;
  if (!scene) scene.emplace();
  sim::add_obstacles(*scene, obstacles);
  return scene;
}

}  // namespace

void add_execute(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "execute", "Execute a trajectory on the simulated Panda (Bullet, Cartesian impedance control) and report");
  auto server = add_server_options(cmd);
  cmd->add_option("skill", o->ref, "LIB/SKILL, LIB/SKILL:N or LIB/SKILL@alias (fetched from mimicd; --server grpc://HOST:PORT streams it over gRPC)");
  add_rollout_options(cmd, o->rollout, PointsNeeded::with_a_skill);
  cmd->add_option("--trajectory", o->trajectory_file, "A trajectory file (.json or .csv) instead of a skill")
      ->check(CLI::ExistingFile);
  cmd->add_option("--scene", o->scene, "paper (built around the trajectory), none, or a scene JSON file")
      ->capture_default_str();
  cmd->add_option("--write-scene", o->write_scene, "Write the scene used as JSON");
  cmd->add_option("--law", o->law, "tracking (damped velocity error + feed-forward + posture) or paper (exactly: J^T(-K e - D xdot) + C qdot + G)")
      ->check(CLI::IsMember({"tracking", "paper"}))
      ->capture_default_str();
  cmd->add_option("--stiffness", o->run.control.translational_stiffness, "Translational stiffness, N/m")
      ->check(CLI::Range(1.0, 5000.0))
      ->capture_default_str();
  cmd->add_option("--rotational-stiffness", o->run.control.rotational_stiffness, "Rotational stiffness, Nm/rad")
      ->check(CLI::Range(0.1, 300.0))
      ->capture_default_str();
  cmd->add_option("--nullspace-stiffness", o->run.control.nullspace_stiffness, "Posture stiffness of the tracking law, Nm/rad")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--gripper-force", o->run.gripper_force, "Finger force limit, N")
      ->check(CLI::Range(0.5, 100.0))
      ->capture_default_str();
  cmd->add_option("--solver-iterations", o->run.sim.solver_iterations, "Bullet constraint solver iterations")
      ->check(CLI::Range(1, 500))
      ->capture_default_str();
  cmd->add_flag("--no-reflexes", [o](std::int64_t) { o->run.reflexes = false; },
                "Run on where a Panda's reflexes would stop it (to study a trajectory past the robot's limits)");
  cmd->add_flag("--limit-torque", o->run.control.limit_torque,
                "Clip the command at the torque and torque-rate limits (libfranka's limit_rate) instead of a reflex");
  cmd->add_option("--log", o->log_file, "Write the run as CSV (100 Hz)");
  cmd->add_option("--plot", o->plot_file, "Write desired vs actual X, Y, Z, yaw, pitch, roll, gripper as SVG");
  cmd->add_option("--demo", o->demo_file, "With --plot: the demonstration beside it (track .json, or .csv), as the paper's Fig. 5")
      ->check(CLI::ExistingFile);
  cmd->add_option("--report", o->report_file, "Write the report as JSON");
  cmd->callback([o, server] {
    o->run.control.law = o->law == "paper" ? sim::ImpedanceLaw::paper : sim::ImpedanceLaw::tracking;
    const Fetched fetched = fetch(*o, *server);
    const Trajectory& trajectory = fetched.trajectory;
    if (!o->demo_file.empty() && o->plot_file.empty()) throw InputError("--demo", "is drawn in the plot: give --plot too");
    std::optional<DemoOverlay> demo;  // read before the run, so a bad file costs nothing
    if (!o->demo_file.empty()) demo = load_demo_overlay(o->demo_file, trajectory.samples.back().t);
    const std::optional<sim::Scene> scene = load_scene(*o, trajectory);
    if (!o->write_scene.empty() && scene) write_file_atomically(o->write_scene, sim::scene_to_json(*scene).dump(1) + "\n");
    std::vector<sim::ExecutionSample> log;
    const sim::ExecutionReport r = sim::execute(trajectory, scene, o->run, &log);
    Json report = sim::execution_report_json(r);
    // The executed trajectory against the robot's limits (as a reply's feasibility), and how the
    // server scaled it.
    const robot::Robot& robot = robot::Robot::panda();
    const robot::Assessment assessed = robot::assess_trajectory(robot, trajectory);
    plan::PlannedTrajectory as_run;
    as_run.limited.feasibility = assessed.feasibility;
    as_run.limited.start_q = assessed.start_q;
    as_run.requested_duration = trajectory.samples.back().t - trajectory.samples.front().t;
    Json limits = plan::limits_json(robot, as_run);
    report["feasibility"] = limits["feasibility"];
    if (assessed.unreachable_at) report["feasibility"]["unreachable_at"] = *assessed.unreachable_at;
    if (!fetched.time_scaling.is_null()) report["time_scaling"] = fetched.time_scaling;
    limits.erase("time_scaling");
    if (!fetched.time_scaling.is_null()) limits["time_scaling"] = fetched.time_scaling;
    const auto stopped = [&] {
      char buf[320];
      std::snprintf(buf, sizeof buf, "stopped by a reflex: %s at t = %.3f s (%s)", r.reflex->name.c_str(), r.reflex->t,
                    r.reflex->detail.c_str());
      return ExitStatus{kExitTaskFailed, buf};
    };
    if (!o->log_file.empty()) write_file_atomically(o->log_file, sim::execution_log_csv(log));
    if (!o->plot_file.empty()) {
      write_file_atomically(o->plot_file, sim::execution_plot_svg(log, o->ref.empty() ? o->trajectory_file : o->ref,
                                                                  demo ? &*demo : nullptr));
    }
    if (!o->report_file.empty()) write_file_atomically(o->report_file, report.dump(1) + "\n");
    if (json_output()) {
      print_json(report);
      if (r.reflex) throw stopped();
      if (r.has_task && !r.success) throw ExitStatus{kExitTaskFailed, "task failed: the payload did not end inside the goal region"};
      return;
    }
    std::printf("tracking: position rms %.2f mm, max %.2f mm; orientation rms %.2f deg, max %.2f deg\n",
                report["position_rms_mm"].get<double>(), report["position_max_mm"].get<double>(),
                report["orientation_rms_deg"].get<double>(), report["orientation_max_deg"].get<double>());
    char obstacles[64] = "none";
    if (std::isfinite(r.min_obstacle_distance))
      std::snprintf(obstacles, sizeof obstacles, "%.1f mm closest", r.min_obstacle_distance * 1e3);
    std::printf("executed: joint margin %.3f rad, torque saturated %.3f s; obstacles: %s\n", r.joint_limit_margin,
                r.saturation_time, obstacles);
    std::printf("%s\n", limits_summary(limits).c_str());
    if (r.reflex) std::printf("reflex: %s at t = %.3f s (%s)\n", r.reflex->name.c_str(), r.reflex->t, r.reflex->detail.c_str());
    std::printf("simulated %.2f s in %.2f s (%.0fx real time)\n", r.simulated_time, r.wall_time,
                r.wall_time > 0 ? r.simulated_time / r.wall_time : 0.0);
    if (r.reflex) throw stopped();
    if (r.has_task) {
      std::printf("task: %s (payload at %.3f, %.3f, %.3f%s)\n", r.success ? "success" : "FAILED", r.payload_final.x(),
                  r.payload_final.y(), r.payload_final.z(), r.held_task ? ", to be held at the goal" : "");
      if (!r.success) throw ExitStatus{kExitTaskFailed, "task failed: the payload did not end inside the goal region"};
    }
  });
}

}  // namespace mimic::cli
