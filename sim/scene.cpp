#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/json/json_reader.hpp"
#include "sim/panda_sim.hpp"
#include "sim/trajectory_target.hpp"

namespace mimic::sim {

namespace {

using namespace mimic::json_detail;
constexpr double deg = std::numbers::pi / 180;
// The Franka Hand about the TCP (robot/panda.urdf): the pads' bottom 9.7 mm below it, the
// palm's underside 45.9 mm above it (its box's face at z_hand 0.0575, the TCP at 0.1034); the
// fingers open 4 cm each and close at 0.1 m/s (PandaSim::kFingerOpen, kFingerSpeed).
constexpr double kPadBelowTcp = 0.0097;
constexpr double kPalmAboveTcp = 0.0459;
constexpr double kPalmClearance = 0.005;
constexpr double kFingerOpen = PandaSim::kFingerOpen, kFingerSpeed = PandaSim::kFingerSpeed;

Eigen::Isometry3d pose(const Eigen::Vector3d& p, double yaw, double pitch = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return t;
}

SceneObject box(std::string name, const Eigen::Isometry3d& at, const Eigen::Vector3d& size) {
  SceneObject o;
  o.name = std::move(name);
  o.pose = at;
  o.half_extents = 0.5 * size;
  return o;
}

// The cup (8 cm across, 12 cm high) midway between two points, on the table, under the carry.
SceneObject cup_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d mid = 0.5 * (a + b);
  SceneObject cup;
  cup.name = "cup";
  cup.shape = SceneObject::Shape::cylinder;
  cup.pose = pose({mid.x(), mid.y(), 0.06}, 0);
  cup.half_extents = Eigen::Vector3d(0.04, 0.04, 0.06);
  return cup;
}

}  // namespace

bool GoalRegion::contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d local = pose.inverse() * p;
  return std::abs(local.x()) <= half_extents.x() && std::abs(local.y()) <= half_extents.y() && local.z() >= 0 &&
         local.z() <= 2 * half_extents.z();
}

Scene paper_scene(const Trajectory& trajectory) {
  const auto& s = trajectory.samples;
  std::size_t close = s.size(), open = s.size();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (close == s.size() && s[i].gripper > 0.5) close = i;
    else if (close < s.size() && open == s.size() && s[i].gripper < 0.5) open = i;
  }
  if (close == s.size()) throw InputError("trajectory", "the gripper never closes: the paper scene has nothing to pick");
  const bool held = open == s.size();  // it ends holding the sponge: the task is to carry it there

  Scene scene;
  scene.objects.push_back(box("table", pose({0.45, 0, -0.025}, 0), {1.3, 1.5, 0.05}));

  // The sponge, its long side along the TCP's x (the hand's fingers) when the gripper closes,
  // at the height the pads close on it: the lowest the TCP goes from the moment the closing
  // pads reach its sides (the fingers close at kFingerSpeed from kFingerOpen) for the second
  // after, so the held sponge is never pressed into its stand and the pads, which reach from
  // kPadBelowTcp below the TCP to about as far above it, grip its middle. A demonstrated hand
  // closes as it lifts (the example skill's rises 3.5 cm while its fingers close): a sponge
  // at the lowest the open hand came, as before, lay under the pads when they met and was
  // pinched by its top edge or missed (the drops of docs/obstacles.md#the-paper-scene). Not
  // higher, though, than the open hand came down over it in the second before the close leaves
  // room under its palm (kPalmAboveTcp, kPalmClearance): there the pads grip it lower on their
  // faces. It lies where the TCP is when the fingertips come down past its top: a generalized
  // trajectory drifts sideways on its way down (the DMP's pull toward a new goal), and a finger
  // landing on the sponge would push it off; drift after that only slides it between the open
  // fingers, on a stand wide enough to keep it. Closed from the first sample (a demonstration
  // that begins holding its object): the sponge is between the pads there, held from the start,
  // on no stand.
  const bool held_from_start = close == 0;
  const Eigen::Vector3d sponge_size(0.09, 0.06, 0.04);
  const double contact = s[close].t + (kFingerOpen - 0.5 * sponge_size.y()) / kFingerSpeed;
  Eigen::Vector3d grasp = s[close].position;
  if (!held_from_start) {
    grasp.z() = std::numeric_limits<double>::infinity();
    for (std::size_t i = close; i < std::min(open, s.size()) && s[i].t <= contact + 1.0; ++i)
      if (s[i].t >= contact) grasp.z() = std::min(grasp.z(), s[i].position.z());
    if (!std::isfinite(grasp.z())) grasp.z() = s[close].position.z();  // opened again before the pads met it
    double lowest_open = s[close].position.z();
    for (std::size_t i = close; i-- > 0 && s[i].t >= s[close].t - 1.0;) lowest_open = std::min(lowest_open, s[i].position.z());
    grasp.z() = std::min(grasp.z(), lowest_open + kPalmAboveTcp - kPalmClearance - 0.5 * sponge_size.z());
  }
  const Eigen::Matrix3d tcp = tcp_from_gripper(s[close].orientation).toRotationMatrix();
  // The sponge lies on a stand (or the table) beneath it: a gripper whose approach (the TCP's z)
  // points up at the close comes from below, its hand under the sponge, where the stand is. No
  // placement of this scene lets the arm through: refused, rather than a run stopped by a reflex
  // when the arm meets the stand.
  if (tcp(2, 2) > 0) {
    char buf[220];
    std::snprintf(buf, sizeof buf,
                  "the gripper approaches the sponge from below where it closes (t = %.3f s: its approach points up, z %.2f): "
                  "the paper scene's sponge lies on a stand and is picked from above",
                  s[close].t, tcp(2, 2));
    throw InputError("trajectory", buf);
  }
  const double sponge_yaw = std::atan2(tcp(1, 0), tcp(0, 0));
  const double sponge_top = grasp.z() + 0.5 * sponge_size.z();
  if (grasp.z() < 0.5 * sponge_size.z())
    throw InputError("trajectory", "the gripper closes too low to pinch a sponge on the table (TCP z " +
                                       std::to_string(grasp.z()) + " m)");
  std::size_t dip = close;
  while (dip > 0 && s[dip - 1].position.z() - kPadBelowTcp < sponge_top) --dip;
  const Eigen::Vector3d sponge_centre(s[dip].position.x(), s[dip].position.y(), sponge_top - 0.5 * sponge_size.z());
  SceneObject sponge = box("sponge", pose(sponge_centre, sponge_yaw), sponge_size);
  sponge.mass = 0.03;
  sponge.friction = 1.0;
  sponge.spinning_friction = 0.001;
  sponge.contact_stiffness = 1e4;  // soft: a sponge gives under the pads
  sponge.contact_damping = 300;
  sponge.obstacle = false;
  scene.payload = sponge.name;
  const double stand_height = sponge_top - sponge_size.z();
  if (held_from_start)
    ;  // in the gripper already: no stand under it (the arm may start by lowering it)
  else if (stand_height > 0.002)
    // Half as wide as the sponge across the fingers' line: the fingers that close on its sides
    // pass beside the stand, not onto it, though a gripper tilted about its approach (a hand
    // that grasps from a slant) brings one fingertip lower than the sponge's bottom. The open
    // fingers keep the sponge over it across; along the fingers it is as long as before.
    scene.objects.push_back(box("stand", pose({sponge_centre.x(), sponge_centre.y(), 0.5 * stand_height}, sponge_yaw),
                                {0.16, 0.5 * sponge_size.y(), stand_height}));
  else
    sponge.pose.translation().z() = 0.5 * sponge_size.z();
  scene.objects.push_back(sponge);

  // Held at the end: the goal is around the TCP's last position (the sponge between the pads,
  // centred on the TCP), and the cup sits midway under the carry.
  if (held) {
    const Eigen::Vector3d end = s.back().position;
    const Eigen::Vector3d half(0.05, 0.05, 0.05);
    scene.held = true;
    scene.goal.pose = pose(end - Eigen::Vector3d(0, 0, half.z()), 0);
    scene.goal.half_extents = half;
    // The cup only where the carry passes well above it (a demo that ends holding may end low).
    if (std::min(grasp.z(), end.z()) > 0.12 + 0.06) scene.objects.push_back(cup_between(grasp, end));
    return scene;
  }

  // The box where the gripper opens; its x axis points away from the robot's base.
  const Eigen::Vector3d release = s[open].position;
  const double box_yaw = std::atan2(release.y(), release.x());
  const Eigen::Vector2d inside(0.12, 0.20);
  const double wall = 0.01, height = 0.17, slope = 50 * deg;
  const Eigen::Isometry3d frame = pose({release.x(), release.y(), 0}, box_yaw);
  const auto part = [&](const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double pitch = 0) {
    SceneObject o = box(name, frame * pose(centre, 0, pitch), size);
    o.friction = 0.8;
    scene.objects.push_back(o);
  };
  part("box_near_wall", {-(0.5 * inside.x() + 0.5 * wall), 0, 0.5 * height}, {wall, inside.y() + 2 * wall, height});
  part("box_far_wall", {0.5 * inside.x() + 0.5 * wall, 0, 0.5 * height}, {wall, inside.y() + 2 * wall, height});
  part("box_left_wall", {0, 0.5 * inside.y() + 0.5 * wall, 0.5 * height}, {inside.x(), wall, height});
  part("box_right_wall", {0, -(0.5 * inside.y() + 0.5 * wall), 0.5 * height}, {inside.x(), wall, height});
  // The floor: a slab at 50 deg from the near wall's top side down to the far wall's foot.
  const double rise = inside.x() * std::tan(slope), length = inside.x() / std::cos(slope), thick = 0.01;
  const Eigen::Vector3d normal(std::sin(slope), 0, std::cos(slope));  // of the slab pitched by +slope
  part("box_floor", Eigen::Vector3d(0, 0, 0.5 * rise) - 0.5 * thick * normal, {length, inside.y(), thick}, slope);
  scene.goal.pose = frame;
  scene.goal.half_extents = Eigen::Vector3d(0.5 * inside.x(), 0.5 * inside.y(), 0.5 * height);

  scene.objects.push_back(cup_between(grasp, release));
  return scene;
}

Scene scene_from_json(const nlohmann::json& j) {
  check_header(j, "scene", 1);
  Scene scene;
  const Json& objects = array(member(j, "objects", ""), "objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string at = index("objects", i);
    const Json& o = objects[i];
    SceneObject out;
    out.name = string(member(o, "name", at), join(at, "name"));
    const std::string shape = o.contains("shape") ? string(o["shape"], join(at, "shape")) : "box";
    if (shape == "box") out.shape = SceneObject::Shape::box;
    else if (shape == "cylinder") out.shape = SceneObject::Shape::cylinder;
    else if (shape == "sphere") out.shape = SceneObject::Shape::sphere;
    else throw InputError(join(at, "shape"), "must be box, cylinder or sphere, not " + shape);
    const Vec3 size = vec3(member(o, "size", at), join(at, "size"));
    if (!(size.minCoeff() > 0) || size.maxCoeff() > 100) throw InputError(join(at, "size"), "each side must be in (0, 100] m");
    out.half_extents = 0.5 * size;
    out.pose.translation() = vec3(member(o, "position", at), join(at, "position"));
    if (o.contains("orientation")) out.pose.linear() = quat_wxyz(o["orientation"], join(at, "orientation")).toRotationMatrix();
    const auto optional_number = [&](const char* key, double fallback, double lo, double hi) {
      if (!o.contains(key)) return fallback;
      const double v = number(o[key], join(at, key));
      if (!(v >= lo && v <= hi))
        throw InputError(join(at, key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return v;
    };
    out.mass = optional_number("mass", 0, 0, 1000);
    out.friction = optional_number("friction", out.friction, 0, 10);
    out.spinning_friction = optional_number("spinning_friction", 0, 0, 10);
    out.rolling_friction = optional_number("rolling_friction", 0, 0, 10);
    out.contact_stiffness = optional_number("contact_stiffness", 0, 0, 1e9);
    out.contact_damping = optional_number("contact_damping", 0, 0, 1e9);
    out.obstacle = o.contains("obstacle") ? boolean(o["obstacle"], join(at, "obstacle")) : out.mass == 0;
    scene.objects.push_back(out);
  }
  scene.payload = string(member(j, "payload", ""), "payload");
  if (j.contains("held")) scene.held = boolean(j["held"], "held");
  bool found = false;
  for (const auto& o : scene.objects) found |= o.name == scene.payload && o.mass > 0;
  if (!found) throw InputError("payload", "must name an object of the scene with a mass");
  const Json& goal = member(j, "goal", "");
  scene.goal.pose.translation() = vec3(member(goal, "position", "goal"), "goal.position");
  if (goal.contains("orientation")) scene.goal.pose.linear() = quat_wxyz(goal["orientation"], "goal.orientation").toRotationMatrix();
  const Vec3 size = vec3(member(goal, "size", "goal"), "goal.size");
  if (!(size.minCoeff() > 0)) throw InputError("goal.size", "each side must be positive");
  scene.goal.half_extents = 0.5 * size;
  return scene;
}

nlohmann::json scene_to_json(const Scene& s) {
  Json objects = Json::array();
  for (const auto& o : s.objects) {
    objects.push_back({{"name", o.name},
                       {"shape", o.shape == SceneObject::Shape::box ? "box" : o.shape == SceneObject::Shape::sphere ? "sphere" : "cylinder"},
                       {"size", vec3_json(2 * o.half_extents)},
                       {"position", vec3_json(o.pose.translation())},
                       {"orientation", quat_json(Quat(o.pose.linear()))},
                       {"mass", o.mass},
                       {"friction", o.friction},
                       {"spinning_friction", o.spinning_friction},
                       {"rolling_friction", o.rolling_friction},
                       {"contact_stiffness", o.contact_stiffness},
                       {"contact_damping", o.contact_damping},
                       {"obstacle", o.obstacle}});
  }
  return {{"kind", "scene"},
          {"schema_version", 1},
          {"objects", objects},
          {"payload", s.payload},
          {"held", s.held},
          {"goal",
           {{"position", vec3_json(s.goal.pose.translation())},
            {"orientation", quat_json(Quat(s.goal.pose.linear()))},
            {"size", vec3_json(2 * s.goal.half_extents)}}}};
}

}  // namespace mimic::sim
