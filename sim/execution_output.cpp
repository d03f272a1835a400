#include "sim/execution_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/plot/append_printf.hpp"
#include "core/geometry/rotation.hpp"

namespace mimic::sim {

namespace {

constexpr double to_deg = 180 / std::numbers::pi;

// The hand's yaw, pitch and roll (the paper's Fig. 5 and eq. 6).
EulerYpr angles(const Eigen::Quaterniond& gripper) { return euler_from_quat(hand_from_gripper(gripper)); }

}  // namespace

std::string execution_log_csv(const std::vector<ExecutionSample>& log) {
  std::string out =
      "t,x_des,y_des,z_des,x,y,z,yaw_des,pitch_des,roll_des,yaw,pitch,roll,gripper_des,finger_width,"
      "obstacle_distance,payload_x,payload_y,payload_z,saturated,q1,q2,q3,q4,q5,q6,q7,tau1,tau2,tau3,tau4,tau5,tau6,tau7\n";
  for (const ExecutionSample& s : log) {
    const EulerYpr d = angles(s.desired_orientation), a = angles(s.orientation);
    append_printf(out, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,", s.t, s.desired_position.x(), s.desired_position.y(),
           s.desired_position.z(), s.position.x(), s.position.y(), s.position.z());
    append_printf(out, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,", d.yaw * to_deg, d.pitch * to_deg, d.roll * to_deg, a.yaw * to_deg,
           a.pitch * to_deg, a.roll * to_deg);
    append_printf(out, "%.0f,%.5f,%.5f,%.5f,%.5f,%.5f,%d", s.desired_gripper, s.finger_width, s.obstacle_distance, s.payload.x(),
           s.payload.y(), s.payload.z(), s.saturated ? 1 : 0);
    for (int i = 0; i < kArmDof; ++i) append_printf(out, ",%.5f", s.q[i]);
    for (int i = 0; i < kArmDof; ++i) append_printf(out, ",%.4f", s.tau[i]);
    out += '\n';
  }
  return out;
}

nlohmann::json execution_report_json(const ExecutionReport& r) {
  nlohmann::json j = {{"kind", "execution_report"},
                      {"schema_version", 1},
                      {"position_rms_mm", r.position_rms * 1e3},
                      {"position_max_mm", r.position_max * 1e3},
                      {"orientation_rms_deg", r.orientation_rms * to_deg},
                      {"orientation_max_deg", r.orientation_max * to_deg},
                      {"final_position_error_mm", r.final_position_error * 1e3},
                      {"joint_limit_margin_rad", r.joint_limit_margin},
                      {"torque_saturation_s", r.saturation_time},
                      {"duration_s", r.duration},
                      {"simulated_s", r.simulated_time},
                      {"wall_s", r.wall_time},
                      {"real_time_factor", r.wall_time > 0 ? r.simulated_time / r.wall_time : 0.0},
                      {"start_q", std::vector<double>(r.start_q.data(), r.start_q.data() + kArmDof)}};
  j["min_obstacle_distance_mm"] =
      std::isfinite(r.min_obstacle_distance) ? nlohmann::json(r.min_obstacle_distance * 1e3) : nlohmann::json(nullptr);
  if (std::isfinite(r.min_payload_obstacle_distance)) j["min_payload_obstacle_distance_mm"] = r.min_payload_obstacle_distance * 1e3;
  j["reflex"] = r.reflex ? nlohmann::json{{"name", r.reflex->name}, {"t", r.reflex->t}, {"detail", r.reflex->detail}}
                         : nlohmann::json(nullptr);
  if (r.has_task) {
    j["task"] = {{"success", r.success},
                 {"held", r.held_task},
                 {"payload_final", {r.payload_final.x(), r.payload_final.y(), r.payload_final.z()}}};
  }
  return j;
}

std::string execution_plot_svg(const std::vector<ExecutionSample>& log, const std::string& title, const DemoOverlay* demo) {
  PoseSeries desired{"desired", "#1f5fbf", true, {}, {}, {}, {}}, actual{"actual", "#c0392b", false, {}, {}, {}, {}};
  for (const ExecutionSample& s : log) {
    desired.t.push_back(s.t);
    desired.position.push_back(s.desired_position);
    desired.orientation.push_back(s.desired_orientation);
    desired.gripper.push_back(s.desired_gripper);
    actual.t.push_back(s.t);
    actual.position.push_back(s.position);
    actual.orientation.push_back(s.orientation);
    actual.gripper.push_back(1 - s.finger_width / 0.08);
  }
  return pose_plot_svg(title, {std::move(desired), std::move(actual)}, "gripper: 1 closed; 1 - width / 8 cm", demo);
}

}  // namespace mimic::sim
