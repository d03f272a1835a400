#include "core/obstacles/obstacle_extent.hpp"

#include <cmath>

namespace mimic {

Eigen::Matrix3d obstacle_axes(const Obstacle& o) {
  if (o.shape != Obstacle::Shape::box) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(o.yaw, Vec3::UnitZ()).toRotationMatrix();
}

double half_width(const Obstacle& o, const Eigen::Matrix3d& axes, const Vec3& n) {
  switch (o.shape) {
    case Obstacle::Shape::sphere: return o.radius;
    case Obstacle::Shape::box: return (axes.transpose() * n).cwiseAbs().dot(o.half_extents);
    case Obstacle::Shape::cylinder: return o.radius * std::hypot(n.x(), n.y()) + o.half_height * std::abs(n.z());
  }
  return 0;
}

double level_radius(const Obstacle& o) {
  switch (o.shape) {
    case Obstacle::Shape::sphere:
    case Obstacle::Shape::cylinder: return o.radius;
    case Obstacle::Shape::box: return o.half_extents.head<2>().norm();
  }
  return 0;
}

}  // namespace mimic
