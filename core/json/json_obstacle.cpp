#include "core/json/json_obstacle.hpp"

#include <set>

#include "core/json/json_reader.hpp"

namespace mimic {

using namespace json_detail;

Obstacle obstacle_from_json(const Json& j, const std::string& at) {
  if (!j.is_object()) throw InputError(at, "must be an object {shape, position, ...}");
  static const std::set<std::string> known = {"name", "shape", "position", "radius", "height", "size", "yaw", "margin", "frame"};
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) throw InputError(join(at, key), "is not an obstacle field (name, shape, position, radius, height, size, yaw, margin, frame)");
  Obstacle o;
  if (j.contains("name")) o.name = string(j["name"], join(at, "name"));
  if (o.name.size() > 64) throw InputError(join(at, "name"), "must be at most 64 characters");
  const std::string shape = string(member(j, "shape", at), join(at, "shape"));
  if (shape == "sphere") o.shape = Obstacle::Shape::sphere;
  else if (shape == "box") o.shape = Obstacle::Shape::box;
  else if (shape == "cylinder") o.shape = Obstacle::Shape::cylinder;
  else throw InputError(join(at, "shape"), "must be sphere, box or cylinder, not " + shape);
  if (j.contains("frame")) {
    const std::string frame = string(j["frame"], join(at, "frame"));
    if (frame != "base") throw InputError(join(at, "frame"), "must be base (the robot's base frame, the trajectories' own)");
  }
  o.centre = vec3(member(j, "position", at), join(at, "position"));
  const auto only = [&](const char* key, bool allowed) {
    if (j.contains(key) && !allowed) throw InputError(join(at, key), std::string("is not a field of a ") + shape);
  };
  only("radius", o.shape != Obstacle::Shape::box);
  only("height", o.shape == Obstacle::Shape::cylinder);
  only("size", o.shape == Obstacle::Shape::box);
  only("yaw", o.shape == Obstacle::Shape::box);
  if (o.shape != Obstacle::Shape::box) o.radius = number(member(j, "radius", at), join(at, "radius"));
  if (o.shape == Obstacle::Shape::cylinder) o.half_height = 0.5 * number(member(j, "height", at), join(at, "height"));
  if (o.shape == Obstacle::Shape::box) {
    o.half_extents = 0.5 * vec3(member(j, "size", at), join(at, "size"));
    if (j.contains("yaw")) o.yaw = number(j["yaw"], join(at, "yaw"));
  }
  if (j.contains("margin")) o.margin = number(j["margin"], join(at, "margin"));
  check_obstacle(o, at);
  return o;
}

std::vector<Obstacle> obstacles_from_json(const Json& j, const std::string& at) {
  if (!j.is_array()) throw InputError(at, "must be an array of obstacles");
  if (j.size() > kMaxObstacles) throw InputError(at, "must hold at most " + std::to_string(kMaxObstacles) + " obstacles");
  std::vector<Obstacle> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(obstacle_from_json(j[i], index(at, i)));
  return out;
}

Json obstacle_to_json(const Obstacle& o) {
  Json j = Json::object();
  if (!o.name.empty()) j["name"] = o.name;
  j["shape"] = shape_name(o.shape);
  j["position"] = vec3_json(o.centre);
  switch (o.shape) {
    case Obstacle::Shape::sphere: j["radius"] = o.radius; break;
    case Obstacle::Shape::cylinder:
      j["radius"] = o.radius;
      j["height"] = 2 * o.half_height;
      break;
    case Obstacle::Shape::box:
      j["size"] = vec3_json(2 * o.half_extents);
      if (o.yaw != 0) j["yaw"] = o.yaw;
      break;
  }
  j["margin"] = o.margin;
  return j;
}

Json obstacles_to_json(const std::vector<Obstacle>& obstacles) {
  Json a = Json::array();
  for (const Obstacle& o : obstacles) a.push_back(obstacle_to_json(o));
  return a;
}

}  // namespace mimic
