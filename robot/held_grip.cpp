#include "robot/held_grip.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "robot/tool_frame.hpp"

namespace mimic::robot {
namespace {

// A shape's extent along the z of the frame `in_frame` places it in ([lo, hi]).
std::pair<double, double> z_extent(const Eigen::Isometry3d& in_frame, const CollisionShape& s) {
  const Eigen::Isometry3d at = in_frame * s.origin;
  Vec3 h = s.half_extents;
  if (s.kind == CollisionShape::Kind::sphere) h = Vec3::Constant(s.radius);
  if (s.kind == CollisionShape::Kind::capsule) h = Vec3(s.radius, s.radius, s.radius + 0.5 * s.length);
  const double half = at.linear().row(2).cwiseAbs().dot(h);
  return {at.translation().z() - half, at.translation().z() + half};
}

}  // namespace

ToolBox held_box_in_grip(const RobotDescription& robot, const Vec3& size, const char* tcp_link) {
  const int tcp = robot.link(tcp_link);
  if (tcp < 0 || robot.links[static_cast<std::size_t>(tcp)].parent_joint < 0)
    throw std::runtime_error(std::string("the robot has no tool link ") + tcp_link);
  const JointDescription& tcp_joint =
      robot.joints[static_cast<std::size_t>(robot.links[static_cast<std::size_t>(tcp)].parent_joint)];
  const int hand = tcp_joint.parent_link;
  const Eigen::Isometry3d hand_in_tcp = tcp_joint.origin.inverse();
  // In the TCP frame, z the approach (toward the fingertips): the palm's face toward the
  // fingers, and the span of the fingers' shapes (pads and the fingers' inner sides alike grip).
  double palm = -std::numeric_limits<double>::infinity();
  for (const CollisionShape& s : robot.links[static_cast<std::size_t>(hand)].shapes)
    palm = std::max(palm, z_extent(hand_in_tcp, s).second);
  double fingers_top = std::numeric_limits<double>::infinity(), fingers_bottom = -fingers_top;
  for (const JointDescription& j : robot.joints) {
    if (j.parent_link != hand || j.child_link == tcp) continue;
    for (const CollisionShape& s : robot.links[static_cast<std::size_t>(j.child_link)].shapes) {
      const auto [lo, hi] = z_extent(hand_in_tcp * j.origin, s);
      fingers_top = std::min(fingers_top, lo);
      fingers_bottom = std::max(fingers_bottom, hi);
    }
  }
  if (!(fingers_top < fingers_bottom)) throw std::runtime_error(std::string("the hand of ") + tcp_link + " has no fingers");
  // Touching the fingers: its top above their bottom and its bottom below their top; below the palm.
  const double top = std::max(fingers_top - size.z(), std::min(palm, fingers_bottom));
  const double bottom = fingers_bottom + size.z();
  ToolBox b;
  b.pose = Eigen::Isometry3d(tcp_in_gripper());
  b.pose.translate(Vec3(0, 0, 0.5 * (top + bottom)));
  b.half_extents = Vec3(0.5 * size.x(), 0.5 * size.y(), 0.5 * (bottom - top));
  return b;
}

}  // namespace mimic::robot
