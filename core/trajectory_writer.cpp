#include "core/trajectory_writer.hpp"

#include <charconv>

namespace mimic {
namespace {

void put(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

template <class Get>
void column(std::string& out, const char* name, const Trajectory& t, int width, Get get) {
  out += ",\"";
  out += name;
  out += "\":[";
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    if (i) out += ',';
    if (width > 1) out += '[';
    for (int c = 0; c < width; ++c) {
      if (c) out += ',';
      put(out, get(t.samples[i], c));
    }
    if (width > 1) out += ']';
  }
  out += ']';
}

}  // namespace

void write_trajectory_json(const Trajectory& t, std::string& out) {
  out.clear();
  out.reserve(64 + t.samples.size() * 420);
  out += "{\"kind\":\"trajectory\",\"schema_version\":1,\"reached_goal\":";
  out += t.reached_goal ? "true" : "false";
  column(out, "t", t, 1, [](const TrajectorySample& s, int) { return s.t; });
  column(out, "position", t, 3, [](const TrajectorySample& s, int c) { return s.position[c]; });
  column(out, "velocity", t, 3, [](const TrajectorySample& s, int c) { return s.velocity[c]; });
  column(out, "acceleration", t, 3, [](const TrajectorySample& s, int c) { return s.acceleration[c]; });
  column(out, "orientation", t, 4, [](const TrajectorySample& s, int c) {
    return c == 0 ? s.orientation.w() : s.orientation.vec()[c - 1];
  });
  column(out, "angular_velocity", t, 3, [](const TrajectorySample& s, int c) { return s.angular_velocity[c]; });
  column(out, "gripper", t, 1, [](const TrajectorySample& s, int) { return s.gripper; });
  out += "}\n";
}

void write_trajectory_csv(const Trajectory& t, std::string& out) {
  out.clear();
  out.reserve(64 + t.samples.size() * 360);
  out += "t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,gripper\n";
  for (const TrajectorySample& s : t.samples) {
    const double v[18] = {s.t, s.position.x(), s.position.y(), s.position.z(), s.velocity.x(),
                          s.velocity.y(), s.velocity.z(), s.acceleration.x(), s.acceleration.y(),
                          s.acceleration.z(), s.orientation.w(), s.orientation.x(), s.orientation.y(),
                          s.orientation.z(), s.angular_velocity.x(), s.angular_velocity.y(),
                          s.angular_velocity.z(), s.gripper};
    for (int c = 0; c < 18; ++c) {
      if (c) out += ',';
      put(out, v[c]);
    }
    out += '\n';
  }
}

}  // namespace mimic
