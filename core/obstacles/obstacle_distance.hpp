#pragma once
// Signed distances to obstacles (core/obstacles/obstacle.hpp): from a point, exact; from an oriented box
// (the gripper's parts, a held object), a lower bound that is exact when the nearest features
// are a face and anything, and never more than the true distance, so a clearance it reports is
// one the shapes really keep (docs/obstacles.md#distances). Negative inside / overlapping.
#include "core/obstacles/obstacle.hpp"

namespace mimic {

// A box in the base frame: centre, axes (columns of rotation), half sides.
struct OrientedBox {
  Vec3 centre = Vec3::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 half_extents = Vec3::Zero();
};

// The signed distance from p to the obstacle's surface, and the unit direction in which it grows
// fastest there (out of the obstacle, away from its nearest point).
struct PointDistance {
  double distance = 0;
  Vec3 direction = Vec3::UnitZ();
};
PointDistance point_distance(const Obstacle& o, const Vec3& p);

// Lower bound of the signed distance between the box and the obstacle, with the direction that
// separates them (from the obstacle toward the box).
PointDistance box_distance(const OrientedBox& b, const Obstacle& o);

}  // namespace mimic
