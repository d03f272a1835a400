#include "core/obstacles/obstacle_distance.hpp"

#include <algorithm>
#include <cmath>

#include "core/obstacles/obstacle_extent.hpp"

namespace mimic {
namespace {

// The signed distance of a point q to the box [-h, h] (its own frame), with its gradient.
PointDistance local_box_distance(const Vec3& q, const Vec3& h) {
  const Vec3 d = q.cwiseAbs() - h;
  PointDistance out;
  if (d.maxCoeff() > 0) {
    const Vec3 outside = d.cwiseMax(0.0);
    out.distance = outside.norm();
    out.direction = outside.cwiseProduct(Vec3(q.x() < 0 ? -1 : 1, q.y() < 0 ? -1 : 1, q.z() < 0 ? -1 : 1)) / out.distance;
  } else {
    Eigen::Index axis = 0;
    out.distance = d.maxCoeff(&axis);
    out.direction = Vec3::Zero();
    out.direction[axis] = q[axis] < 0 ? -1 : 1;
  }
  return out;
}

// The same for a disc-times-segment: radial distance r from the axis, height z from the middle.
PointDistance local_cylinder_distance(const Vec3& q, double radius, double half_height) {
  const double r = std::hypot(q.x(), q.y());
  const Vec3 radial = r > 1e-12 ? Vec3(q.x() / r, q.y() / r, 0) : Vec3::UnitX();
  const double dr = r - radius, dz = std::abs(q.z()) - half_height;
  const double up = q.z() < 0 ? -1 : 1;
  PointDistance out;
  if (dr > 0 || dz > 0) {
    const double a = std::max(dr, 0.0), b = std::max(dz, 0.0);
    out.distance = std::hypot(a, b);
    out.direction = (a * radial + Vec3(0, 0, b * up)) / out.distance;
  } else if (dr > dz) {
    out.distance = dr;
    out.direction = radial;
  } else {
    out.distance = dz;
    out.direction = Vec3(0, 0, up);
  }
  return out;
}

// The point of the obstacle nearest p (p itself when inside); r: its yaw's rotation.
Vec3 nearest_on(const Obstacle& o, const Eigen::Matrix3d& r, const Vec3& p) {
  const Vec3 q = p - o.centre;
  switch (o.shape) {
    case Obstacle::Shape::sphere: {
      const double n = q.norm();
      return n <= o.radius ? p : Vec3(o.centre + q * (o.radius / n));
    }
    case Obstacle::Shape::box: {
      const Vec3 local = (r.transpose() * q).cwiseMax(-o.half_extents).cwiseMin(o.half_extents);
      return o.centre + r * local;
    }
    case Obstacle::Shape::cylinder: {
      Vec3 local = q;
      const double from_axis = std::hypot(q.x(), q.y());
      if (from_axis > o.radius) local.head<2>() *= o.radius / from_axis;
      local.z() = std::clamp(q.z(), -o.half_height, o.half_height);
      return o.centre + local;
    }
  }
  return p;
}

Vec3 nearest_on(const OrientedBox& b, const Vec3& p) {
  const Vec3 local = (b.rotation.transpose() * (p - b.centre)).cwiseMax(-b.half_extents).cwiseMin(b.half_extents);
  return b.centre + b.rotation * local;
}

// The box's half width along the unit axis n (an obstacle's: core/obstacles/obstacle_extent.hpp).
double half_width(const OrientedBox& b, const Vec3& n) { return (b.rotation.transpose() * n).cwiseAbs().dot(b.half_extents); }

}  // namespace

PointDistance point_distance(const Obstacle& o, const Vec3& p) {
  const Vec3 q = p - o.centre;
  switch (o.shape) {
    case Obstacle::Shape::sphere: {
      const double n = q.norm();
      return {n - o.radius, n > 1e-12 ? Vec3(q / n) : Vec3::UnitZ()};
    }
    case Obstacle::Shape::box: {
      const Eigen::Matrix3d r = obstacle_axes(o);
      PointDistance d = local_box_distance(r.transpose() * q, o.half_extents);
      d.direction = r * d.direction;
      return d;
    }
    case Obstacle::Shape::cylinder: return local_cylinder_distance(q, o.radius, o.half_height);
  }
  return {};
}

PointDistance box_distance(const OrientedBox& b, const Obstacle& o) {
  if (o.shape == Obstacle::Shape::sphere) {  // exact: the box's distance from the centre, less the radius
    PointDistance d = local_box_distance(b.rotation.transpose() * (o.centre - b.centre), b.half_extents);
    return {d.distance - o.radius, -(b.rotation * d.direction)};
  }
  // Any unit axis n bounds the distance from below by the gap between the two shapes' extents
  // along it (separating axes); the candidates are the axes on which that bound is exact for
  // face contacts (the faces' normals and the edges' cross products) and the line through a few
  // alternating projections, which converges on the nearest points.
  const Vec3 between = b.centre - o.centre;
  const Eigen::Matrix3d axes = obstacle_axes(o);
  PointDistance best{-1e300, Vec3::UnitZ()};
  const auto consider = [&](Vec3 n) {
    const double len = n.norm();
    if (len < 1e-9) return;
    n /= len;
    if (n.dot(between) < 0) n = -n;
    const double gap = n.dot(between) - half_width(b, n) - half_width(o, axes, n);
    if (gap > best.distance) best = {gap, n};
  };
  for (int i = 0; i < 3; ++i) consider(b.rotation.col(i));
  for (int j = 0; j < 3; ++j) {
    if (o.shape == Obstacle::Shape::cylinder && j < 2) continue;  // a cylinder's one axis, z
    consider(axes.col(j));
    for (int i = 0; i < 3; ++i) consider(b.rotation.col(i).cross(axes.col(j)));
  }
  Vec3 p = b.centre;
  for (int k = 0; k < 6; ++k) {
    const Vec3 on_obstacle = nearest_on(o, axes, p);
    p = nearest_on(b, on_obstacle);
    consider(p - on_obstacle);
    if (o.shape == Obstacle::Shape::cylinder) consider(Vec3(p.x() - o.centre.x(), p.y() - o.centre.y(), 0));
  }
  return best;
}

}  // namespace mimic
