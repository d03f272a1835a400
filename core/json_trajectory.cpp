#include "core/trajectory_writer.hpp"

#include "core/json_codec.hpp"
#include "core/json_reader.hpp"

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
          {"reached_goal", traj.reached_goal}, {"t", t}, {"position", p}, {"velocity", v},
          {"acceleration", a}, {"orientation", q}, {"angular_velocity", w}, {"gripper", g}};
}

Trajectory trajectory_from_json(const Json& j) {
  check_header(j, "trajectory", kTrajectorySchemaVersion);
  Trajectory traj;
  traj.reached_goal = boolean(member(j, "reached_goal", ""), "reached_goal");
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

}  // namespace mimic
