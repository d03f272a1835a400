#pragma once
// Obstacles a trajectory request names (docs/obstacles.md): spheres, boxes and vertical
// cylinders in the robot's base frame, each with the safety margin the path must keep from it.
// Values only: the distances are in core/obstacles/obstacle_distance.hpp, the JSON in core/json/json_obstacle.hpp.
#include <string>
#include <vector>

#include "core/geometry/types.hpp"

namespace mimic {

struct Obstacle {
  enum class Shape { sphere, box, cylinder };
  // Metres: what a margin defaults to, the tracking error of the simulated impedance controller
  // with room to spare (docs/obstacles.md#margin).
  static constexpr double kDefaultMargin = 0.02;
  static constexpr double kMaxMargin = 1.0;
  static constexpr double kMaxSize = 10.0;  // metres: a side or radius beyond this is a typo in units

  std::string name;  // optional; replies name an obstacle by it, else by its index
  Shape shape = Shape::sphere;
  Vec3 centre = Vec3::Zero();         // base frame; a box's or a cylinder's middle
  Vec3 half_extents = Vec3::Zero();   // box: half sides, before its yaw
  double radius = 0;                  // sphere, cylinder
  double half_height = 0;             // cylinder: along the base frame's z
  double yaw = 0;                     // box: radians about the base frame's z
  double margin = kDefaultMargin;     // the clearance the path must keep, metres
};

const char* shape_name(Obstacle::Shape s);

// The label of obstacle i in replies and errors: its name, else "obstacles[i]".
std::string obstacle_label(const std::vector<Obstacle>& obstacles, std::size_t i);

// Throws InputError naming the field (at + ".radius", ...) when a value is out of range.
void check_obstacle(const Obstacle& o, const std::string& at);

}  // namespace mimic
