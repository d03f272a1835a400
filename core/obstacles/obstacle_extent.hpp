#pragma once
// How far an obstacle (core/obstacles/obstacle.hpp) reaches from its centre: along a direction
// (its support, what the separating axes of box_distance compare) and across, level (what a
// sideways detour must pass). One definition per shape, for every caller (docs/obstacles.md#distances).
#include "core/obstacles/obstacle.hpp"

namespace mimic {

// The obstacle's own axes (columns) in the base frame: a box's turned by its yaw about z, the
// base frame's otherwise.
Eigen::Matrix3d obstacle_axes(const Obstacle& o);

// Half the obstacle's width along the unit direction n: the largest n . (x - centre) over its
// points x (its support about its centre; the shapes are symmetric, so n and -n agree).
// `axes`: obstacle_axes(o), passed by callers asking many directions of one obstacle.
double half_width(const Obstacle& o, const Eigen::Matrix3d& axes, const Vec3& n);
inline double half_width(const Obstacle& o, const Vec3& n) { return half_width(o, obstacle_axes(o), n); }

// The radius of the least vertical cylinder about the centre holding the obstacle: its largest
// half width over level directions (a box's half diagonal in plan, whatever its yaw).
double level_radius(const Obstacle& o);

}  // namespace mimic
