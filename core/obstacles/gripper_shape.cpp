#include "core/obstacles/gripper_shape.hpp"

#include <algorithm>

namespace mimic {
namespace {

double box_reach(const ToolBox& b) { return b.pose.translation().norm() + b.half_extents.norm(); }

OrientedBox placed(const ToolBox& b, const Vec3& position, const Eigen::Matrix3d& rotation) {
  return {position + rotation * b.pose.translation(), rotation * b.pose.linear(), b.half_extents};
}

}  // namespace

double GripperShape::reach() const {
  double r = held ? box_reach(*held) : 0.0;
  for (const ToolBox& b : parts) r = std::max(r, box_reach(b));
  return r;
}

void GripperShape::place(const Vec3& position, const Quat& orientation, bool closed, std::vector<OrientedBox>& out) const {
  out.clear();
  const Eigen::Matrix3d rotation = orientation.normalized().toRotationMatrix();
  for (const ToolBox& b : parts) out.push_back(placed(b, position, rotation));
  if (closed && held) out.push_back(placed(*held, position, rotation));
}

}  // namespace mimic
