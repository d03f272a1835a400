#include "sim/execution.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "robot/limited_trajectory.hpp"
#include "robot/path_ik.hpp"
#include "sim/trajectory_target.hpp"

namespace mimic::sim {
using namespace mimic::robot;  // the model, the description, the inverse kinematics (robot/)

namespace {
constexpr double kFingerOpen = PandaSim::kFingerOpen;
// m: within this of an obstacle the arm is in contact (Bullet's contact breaking threshold is
// larger; a millimetre is inside any gap the run's log shows between contacts).
constexpr double kTouching = 0.001;
}  // namespace

ExecutionReport execute(const Trajectory& trajectory, const std::optional<Scene>& scene, const ExecutionOptions& options,
                        std::vector<ExecutionSample>* log) {
  if (trajectory.samples.empty()) throw InputError("trajectory", "has no samples");
  const auto wall_start = std::chrono::steady_clock::now();
  const robot::Robot& robot = robot::Robot::panda();
  const ArmModel& model = robot.model;
  ExecutionReport report;

  const TrajectoryPoint first = trajectory_point(trajectory, trajectory.samples.front().t);
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = first.target.position;
  start.linear() = first.target.orientation.toRotationMatrix();
  // Where the limit check assumed the arm starts (robot/path_ik.hpp: the start from which the
  // whole path keeps inside the joint ranges, found as the check finds it).
  const robot::LimitOptions check;
  const auto path = path_start(robot, trajectory, check_stride(trajectory, check.check_spacing), robot.limits.joint_position_margin);
  const std::optional<IkSolution> ik = path ? std::optional<IkSolution>(path->start) : std::nullopt;
  if (!ik) {
    const Eigen::Vector3d p = first.target.position;
    throw InputError("trajectory", "its first pose (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                                       std::to_string(p.z()) + ") is out of the Panda's reach");
  }
  report.start_q = ik->q;

  PandaSim sim(robot.description, options.sim);
  std::optional<int> payload;
  if (scene) {
    for (const SceneObject& o : scene->objects) {
      const int id = sim.add_object(o);
      if (o.name == scene->payload) payload = id;
    }
    report.has_task = payload.has_value();
    report.held_task = scene->held;
  }
  sim.set_arm_state(ik->q, JointVector::Zero());
  // Closed from the start (a demonstration that begins holding its object): the fingers start on
  // the payload between them (its extent along the TCP's y, the closing axis), not through it.
  double closed = 0.0;
  if (first.gripper_closed && payload) {
    const SceneObject& o = *std::find_if(scene->objects.begin(), scene->objects.end(),
                                         [&](const SceneObject& x) { return x.name == scene->payload; });
    const Eigen::Vector3d closing = first.target.orientation * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d local = o.pose.linear().transpose() * closing;
    if ((o.pose.translation() - first.target.position).norm() < 0.05)
      closed = std::min(kFingerOpen, std::abs(local.dot(o.half_extents.cwiseProduct(local.cwiseSign()))));
  }
  sim.set_finger_position(first.gripper_closed ? closed : kFingerOpen);
  // The run starts with the arm at rest on its start (a robot is brought there first). An
  // obstacle the arm would start inside is a scene the robot cannot be in: the contact's first
  // impulse would fling the arm past its speed limits at once, a reflex before the trajectory
  // begins that says nothing of the trajectory. Refused, naming the object.
  if (scene) {
    for (std::size_t i = 0; i < scene->objects.size(); ++i) {
      const SceneObject& o = scene->objects[i];
      if (!o.obstacle) continue;
      const double d = sim.distance_to_object(static_cast<int>(i));
      if (d < 0) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "the arm at the trajectory's start is %.1f mm inside the %s: move the object or the start",
                      -d * 1e3, o.name.c_str());
        throw InputError("scene", buf);
      }
    }
  }

  ArmData data;
  ImpedanceController controller(model, options.control);
  const JointVector hold = gravity_torques(model, data, ik->q);
  controller.reset(ik->q, hold);
  ReflexMonitor reflexes(robot, hold);

  const double dt = options.sim.time_step;
  const double t0 = trajectory.samples.front().t, t1 = trajectory.samples.back().t;
  const long settle_steps = std::lround(options.settle / dt), follow_steps = std::lround((t1 - t0) / dt),
             hold_steps = std::lround(options.hold / dt);
  const long log_every = std::max(1L, std::lround(options.log_interval / dt));
  double sum_sq_position = 0, sum_sq_orientation = 0;
  long followed = 0, saturated_steps = 0;
  report.min_obstacle_distance = std::numeric_limits<double>::infinity();
  report.joint_limit_margin = std::numeric_limits<double>::infinity();

  for (long k = -settle_steps; k <= follow_steps + hold_steps; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    const TrajectoryPoint point = trajectory_point(trajectory, t);
    const JointVector q = sim.q(), qd = sim.qd();
    const JointVector& tau = controller.update(q, qd, point.target);
    const ControlStatus& status = controller.status();
    if (options.reflexes) {
      if (auto r = reflexes.check(t - t0, q, qd, status.twist, point.target, tau, dt)) {
        // A reflex where the arm meets an object (an obstacle, or the payload it does not hold):
        // the contact is its cause, and the report says so.
        for (std::size_t i = 0; scene && i < scene->objects.size(); ++i) {
          const SceneObject& o = scene->objects[i];
          const bool held = o.name == scene->payload && point.gripper_closed;
          if ((o.obstacle || (o.mass > 0 && !held)) && sim.distance_to_object(static_cast<int>(i)) <= kTouching)
            r->detail += "; the arm touching the " + o.name;
        }
        report.reflex = std::move(r);
        break;  // the robot stops here: no torque applied, no more ticks
      }
    }
    sim.apply_arm_torque(tau);
    sim.set_gripper_target(point.gripper_closed ? 0.0 : kFingerOpen, options.gripper_force);

    const bool following = k >= 0 && k <= follow_steps;
    if (following) {
      const double e = status.position_error.norm(), o = status.orientation_error;
      sum_sq_position += e * e;
      sum_sq_orientation += o * o;
      report.position_max = std::max(report.position_max, e);
      report.orientation_max = std::max(report.orientation_max, o);
      report.joint_limit_margin = std::min(report.joint_limit_margin, joint_limit_margin(model, q));
      ++followed;
    }
    if (status.saturated) ++saturated_steps;
    const bool log_now = (k - (-settle_steps)) % log_every == 0;
    double distance = std::numeric_limits<double>::quiet_NaN();
    if (log_now && scene) {
      distance = sim.distance_to_obstacles();
      if (k >= 0) report.min_obstacle_distance = std::min(report.min_obstacle_distance, distance);
      if (k >= 0 && payload && point.gripper_closed)  // what the gripper carries must clear them too
        for (std::size_t i = 0; i < scene->objects.size(); ++i)
          if (scene->objects[i].obstacle)
            report.min_payload_obstacle_distance =
                std::min(report.min_payload_obstacle_distance, sim.distance_between_objects(*payload, static_cast<int>(i)));
    }
    if (log && log_now) {
      ExecutionSample row;
      row.t = t - t0;
      row.desired_position = point.target.position;
      row.position = status.tool.translation();
      row.desired_orientation = gripper_from_tcp(point.target.orientation);
      row.orientation = gripper_from_tcp(Eigen::Quaterniond(status.tool.linear()));
      row.desired_gripper = point.gripper_closed ? 1 : 0;
      row.finger_width = 2 * sim.finger_position();
      row.obstacle_distance = distance;
      if (payload) row.payload = sim.object_pose(*payload).translation();
      row.q = q;
      row.tau = tau;
      row.saturated = status.saturated;
      log->push_back(row);
    }
    sim.step();
  }

  report.position_rms = std::sqrt(sum_sq_position / static_cast<double>(std::max(1L, followed)));
  report.orientation_rms = std::sqrt(sum_sq_orientation / static_cast<double>(std::max(1L, followed)));
  report.final_position_error = controller.status().position_error.norm();
  report.saturation_time = static_cast<double>(saturated_steps) * dt;
  report.duration = t1 - t0;
  report.simulated_time = sim.time();
  if (payload) {
    report.payload_final = sim.object_pose(*payload).translation();
    report.success = !report.reflex && scene->goal.contains(report.payload_final);
  }
  if (!scene) report.min_obstacle_distance = std::numeric_limits<double>::infinity();
  report.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return report;
}

}  // namespace mimic::sim
