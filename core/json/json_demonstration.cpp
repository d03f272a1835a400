#include <cstdio>

#include "core/json/json_codec.hpp"
#include "core/json/json_reader.hpp"

namespace mimic {
using namespace json_detail;

inline constexpr int kDemonstrationSchemaVersion = 1;

Json to_json(const Demonstration& d) {
  Json t = Json::array(), p = Json::array(), q = Json::array(), g = Json::array();
  for (std::size_t i = 0; i < d.size(); ++i) {
    t.push_back(d.t[i]);
    p.push_back(vec3_json(d.position[i]));
    q.push_back(quat_json(d.orientation[i]));
    g.push_back(d.grip[i]);
  }
  return {{"kind", "demonstration"}, {"schema_version", kDemonstrationSchemaVersion},
          {"t", t}, {"position", p}, {"orientation", q}, {"grip", g}};
}

Demonstration demonstration_from_json(const Json& j) {
  check_header(j, "demonstration", kDemonstrationSchemaVersion);
  Demonstration d;
  d.t = numbers(member(j, "t", ""), "t");
  const std::size_t n = d.t.size();
  const Json& p = array(member(j, "position", ""), "position", n);
  const Json& q = array(member(j, "orientation", ""), "orientation", n);
  d.grip = numbers(member(j, "grip", ""), "grip");
  if (d.grip.size() != n) throw InputError("grip", "must have as many elements as t");
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && !(d.t[i] > d.t[i - 1])) throw InputError(index("t", i), "time must increase");
    d.position.push_back(vec3(p[i], index("position", i)));
    d.orientation.push_back(quat_wxyz(q[i], index("orientation", i)));
    if (d.grip[i] < 0 || d.grip[i] > 1) throw InputError(index("grip", i), "must be between 0 and 1");
  }
  return d;
}

std::string demonstration_to_csv(const Demonstration& d) {
  std::string out = "t,x,y,z,qw,qx,qy,qz,grip\n";
  char buf[320];
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Vec3& p = d.position[i];
    const Quat& q = d.orientation[i];
    const int n = std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                                d.t[i], p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), d.grip[i]);
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace mimic
