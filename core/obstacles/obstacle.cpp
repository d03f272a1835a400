#include "core/obstacles/obstacle.hpp"

#include <cmath>

#include "core/error.hpp"

namespace mimic {

const char* shape_name(Obstacle::Shape s) {
  switch (s) {
    case Obstacle::Shape::sphere: return "sphere";
    case Obstacle::Shape::box: return "box";
    case Obstacle::Shape::cylinder: return "cylinder";
  }
  return "?";
}

std::string obstacle_label(const std::vector<Obstacle>& obstacles, std::size_t i) {
  return obstacles[i].name.empty() ? "obstacles[" + std::to_string(i) + "]" : obstacles[i].name;
}

namespace {

void check_length(double v, const std::string& field, const char* what) {
  if (!std::isfinite(v) || v <= 0 || v > Obstacle::kMaxSize)
    throw InputError(field, std::string(what) + " must be in (0, 10] metres");
}

}  // namespace

void check_obstacle(const Obstacle& o, const std::string& at) {
  if (!o.centre.allFinite() || o.centre.cwiseAbs().maxCoeff() > Obstacle::kMaxSize)
    throw InputError(at + ".position", "must be three finite coordinates within 10 m of the base");
  switch (o.shape) {
    case Obstacle::Shape::sphere: check_length(o.radius, at + ".radius", "a sphere's radius"); break;
    case Obstacle::Shape::cylinder:
      check_length(o.radius, at + ".radius", "a cylinder's radius");
      check_length(2 * o.half_height, at + ".height", "a cylinder's height");
      break;
    case Obstacle::Shape::box:
      for (int a = 0; a < 3; ++a) check_length(2 * o.half_extents[a], at + ".size", "each side of a box");
      if (!std::isfinite(o.yaw) || std::abs(o.yaw) > 7) throw InputError(at + ".yaw", "must be a finite angle in radians, |yaw| <= 7");
      break;
  }
  if (!std::isfinite(o.margin) || o.margin < 0 || o.margin > Obstacle::kMaxMargin)
    throw InputError(at + ".margin", "must be in [0, 1] metres");
}

}  // namespace mimic
