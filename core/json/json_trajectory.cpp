#include "core/csv/trajectory_writer.hpp"

#include "core/json/json_codec.hpp"
#include "core/json/json_reader.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "core/csv/csv.hpp"

namespace mimic {
using namespace json_detail;

inline constexpr int kTrajectorySchemaVersion = 1;

Json to_json(const Trajectory& traj) {
  Json t = Json::array(), p = Json::array(), v = Json::array(), a = Json::array(),
       q = Json::array(), w = Json::array(), g = Json::array();
  for (const TrajectorySample& s : traj.samples) {
    t.push_back(s.t);
    p.push_back(vec3_json(s.position));
    v.push_back(vec3_json(s.velocity));
    a.push_back(vec3_json(s.acceleration));
    q.push_back(quat_json(s.orientation));
    w.push_back(vec3_json(s.angular_velocity));
    g.push_back(s.gripper);
  }
  return {{"kind", "trajectory"}, {"schema_version", kTrajectorySchemaVersion},
          {"reached_goal", traj.reached_goal}, {"goal_distance", traj.goal_distance}, {"t", t}, {"position", p}, {"velocity", v},
          {"acceleration", a}, {"orientation", q}, {"angular_velocity", w}, {"gripper", g}};
}

Trajectory trajectory_from_json(const Json& j) {
  check_header(j, "trajectory", kTrajectorySchemaVersion);
  Trajectory traj;
  traj.reached_goal = boolean(member(j, "reached_goal", ""), "reached_goal");
  if (const auto d = j.find("goal_distance"); d != j.end()) traj.goal_distance = number(*d, "goal_distance");
  const std::vector<double> t = numbers(member(j, "t", ""), "t");
  const std::size_t n = t.size();
  const Json& p = array(member(j, "position", ""), "position", n);
  const Json& v = array(member(j, "velocity", ""), "velocity", n);
  const Json& a = array(member(j, "acceleration", ""), "acceleration", n);
  const Json& q = array(member(j, "orientation", ""), "orientation", n);
  const Json& w = array(member(j, "angular_velocity", ""), "angular_velocity", n);
  const std::vector<double> g = numbers(member(j, "gripper", ""), "gripper");
  if (g.size() != n) throw InputError("gripper", "must have as many elements as t");
  traj.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    TrajectorySample& s = traj.samples[i];
    s.t = t[i];
    if (i > 0 && s.t <= t[i - 1]) throw InputError(index("t", i), "time must increase");
    s.position = vec3(p[i], index("position", i));
    s.velocity = vec3(v[i], index("velocity", i));
    s.acceleration = vec3(a[i], index("acceleration", i));
    s.orientation = quat_wxyz(q[i], index("orientation", i));
    s.angular_velocity = vec3(w[i], index("angular_velocity", i));
    s.gripper = g[i];
  }
  return traj;
}

std::string trajectory_to_csv(const Trajectory& traj) {
  std::string out;
  write_trajectory_csv(traj, out);
  return out;
}

Trajectory trajectory_from_csv(const std::string& text) {
  std::istringstream in(text);
  const std::vector<std::string_view> names = {"t",  "x",  "y",  "z",  "vx", "vy", "vz", "ax", "ay",
                                               "az", "qw", "qx", "qy", "qz", "wx", "wy", "wz", "gripper"};
  std::vector<int> column(names.size(), -1);
  bool header_seen = false;
  Trajectory traj;
  std::string raw;
  int line_number = 0;
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string_view line = csv::trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> cells = csv::split(line);
    if (!header_seen) {
      header_seen = true;
      for (std::size_t c = 0; c < cells.size(); ++c)
        for (std::size_t n = 0; n < names.size(); ++n)
          if (cells[c] == names[n]) column[n] = static_cast<int>(c);
      for (std::size_t n = 0; n < 4; ++n)
        if (column[n] < 0) throw InputError("csv.header", "needs a column " + std::string(names[n]));
      continue;
    }
    std::array<double, 18> v{};
    v[10] = 1;  // qw of the identity when absent
    for (std::size_t n = 0; n < names.size(); ++n) {
      if (column[n] < 0) continue;
      const std::string field = "csv.line " + std::to_string(line_number) + "." + std::string(names[n]);
      if (static_cast<std::size_t>(column[n]) >= cells.size()) throw InputError(field, "missing");
      const std::optional<double> value = csv::number(cells[column[n]]);
      if (!value || !std::isfinite(*value))
        throw InputError(field, "not a finite number: '" + std::string(cells[column[n]]) + "'");
      v[n] = *value;
    }
    TrajectorySample s;
    s.t = v[0];
    s.position = Vec3(v[1], v[2], v[3]);
    s.velocity = Vec3(v[4], v[5], v[6]);
    s.acceleration = Vec3(v[7], v[8], v[9]);
    const Quat q(v[10], v[11], v[12], v[13]);
    if (q.norm() < 1e-9) throw InputError("csv.line " + std::to_string(line_number) + ".qw", "zero quaternion");
    s.orientation = q.normalized();
    s.angular_velocity = Vec3(v[14], v[15], v[16]);
    s.gripper = v[17];
    if (!traj.samples.empty() && !(s.t > traj.samples.back().t))
      throw InputError("csv.line " + std::to_string(line_number) + ".t", "times must increase");
    traj.samples.push_back(s);
  }
  if (!header_seen) throw InputError("csv", "empty");
  if (traj.samples.empty()) throw InputError("csv", "no samples");
  return traj;
}

}  // namespace mimic
