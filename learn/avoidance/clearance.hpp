#pragma once
// The clearance a trajectory's gripper keeps from each obstacle (docs/obstacles.md#clearance):
// the smallest distance, over every sample, between the gripper's boxes (and the held object's,
// while closed) placed at the sample's pose, and the obstacle; a lower bound of the true one
// (core/obstacles/obstacle_distance.hpp), so a path reported clear is clear.
#include <vector>

#include "core/obstacles/gripper_shape.hpp"
#include "core/obstacles/obstacle.hpp"
#include "core/trajectory.hpp"

namespace mimic::avoidance {

struct Clearance {
  double distance = 0;     // m, the smallest along the path (negative: overlapping)
  double t = 0;            // s, the sample where it is smallest (the time of closest approach)
  bool kept = false;       // distance >= the obstacle's margin
};

// One per obstacle, in order. Only samples whose gripper could come nearer than the obstacle's
// current minimum are measured box by box (the rest are bounded by the shape's reach).
std::vector<Clearance> clearances(const Trajectory& trajectory, const std::vector<Obstacle>& obstacles,
                                  const GripperShape& shape);

// The smallest clearance less its margin over the obstacles (>= 0: every margin kept).
double worst_slack(const std::vector<Clearance>& c, const std::vector<Obstacle>& obstacles);

// The distance between the shape at one pose and one obstacle (a lower bound, as above).
PointDistance shape_distance(const GripperShape& shape, const Vec3& position, const Quat& orientation, bool closed,
                             const Obstacle& obstacle, std::vector<OrientedBox>& scratch);

}  // namespace mimic::avoidance
