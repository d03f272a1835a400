#include "learn/avoidance/clearance.hpp"

#include <algorithm>
#include <limits>

namespace mimic::avoidance {

PointDistance shape_distance(const GripperShape& shape, const Vec3& position, const Quat& orientation, bool closed,
                             const Obstacle& obstacle, std::vector<OrientedBox>& scratch) {
  shape.place(position, orientation, closed, scratch);
  PointDistance best{std::numeric_limits<double>::infinity(), Vec3::UnitZ()};
  for (const OrientedBox& b : scratch) {
    // The box lies within its half diagonal of its centre: nothing of it nearer than this.
    if (point_distance(obstacle, b.centre).distance - b.half_extents.norm() >= best.distance) continue;
    const PointDistance d = box_distance(b, obstacle);
    if (d.distance < best.distance) best = d;
  }
  return best;
}

std::vector<Clearance> clearances(const Trajectory& trajectory, const std::vector<Obstacle>& obstacles,
                                  const GripperShape& shape) {
  std::vector<Clearance> out(obstacles.size(), Clearance{std::numeric_limits<double>::infinity(), 0, false});
  std::vector<OrientedBox> boxes;
  const double reach = shape.reach();
  for (const TrajectorySample& s : trajectory.samples) {
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      // Every box lies within `reach` of the sample's point: nothing nearer than this.
      if (point_distance(obstacles[i], s.position).distance - reach >= out[i].distance) continue;
      const double d = shape_distance(shape, s.position, s.orientation, gripper_closed(s.gripper), obstacles[i], boxes).distance;
      if (d < out[i].distance) out[i].distance = d, out[i].t = s.t;
    }
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) out[i].kept = out[i].distance >= obstacles[i].margin;
  return out;
}

double worst_slack(const std::vector<Clearance>& c, const std::vector<Obstacle>& obstacles) {
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.size(); ++i) worst = std::min(worst, c[i].distance - obstacles[i].margin);
  return worst;
}

}  // namespace mimic::avoidance
