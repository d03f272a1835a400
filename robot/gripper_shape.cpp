#include "robot/gripper_shape.hpp"

#include <stdexcept>
#include <string>

#include "robot/held_grip.hpp"
#include "robot/tool_frame.hpp"

namespace mimic::robot {
namespace {

// A shape's bounding box in its link frame (boxes as they are; a sphere or capsule boxed).
ToolBox bounding_box(const CollisionShape& s) {
  ToolBox b;
  b.pose = s.origin;
  switch (s.kind) {
    case CollisionShape::Kind::box: b.half_extents = s.half_extents; break;
    case CollisionShape::Kind::sphere: b.half_extents = Vec3::Constant(s.radius); break;
    case CollisionShape::Kind::capsule: b.half_extents = Vec3(s.radius, s.radius, s.radius + 0.5 * s.length); break;
  }
  return b;
}

// A joint's child frame in its parent with the joint at its widest (prismatic: the upper limit).
Eigen::Isometry3d widest(const JointDescription& j) {
  Eigen::Isometry3d t = j.origin;
  if (j.type == JointDescription::Type::prismatic) t.translate(j.axis * j.upper);
  return t;
}

}  // namespace

Vec3 default_held_size() { return {0.09, 0.06, 0.04}; }

GripperShape gripper_shape(const RobotDescription& robot, const std::optional<Vec3>& held, const char* tcp_link) {
  const int tcp = robot.link(tcp_link);
  if (tcp < 0 || robot.links[static_cast<std::size_t>(tcp)].parent_joint < 0)
    throw std::runtime_error(std::string("the robot has no tool link ") + tcp_link);
  const JointDescription& tcp_joint = robot.joints[static_cast<std::size_t>(robot.links[static_cast<std::size_t>(tcp)].parent_joint)];
  const int hand = tcp_joint.parent_link;
  // The served gripper frame in the hand's: the hand's TCP frame turned back by tcp_in_gripper.
  const Eigen::Isometry3d gripper_in_hand = tcp_joint.origin * Eigen::Isometry3d(tcp_in_gripper().conjugate());
  const Eigen::Isometry3d hand_in_gripper = gripper_in_hand.inverse();
  GripperShape out;
  for (const CollisionShape& s : robot.links[static_cast<std::size_t>(hand)].shapes) {
    ToolBox b = bounding_box(s);
    b.pose = hand_in_gripper * b.pose;
    out.parts.push_back(b);
  }
  for (const JointDescription& j : robot.joints) {
    if (j.parent_link != hand || j.child_link == tcp) continue;
    for (const CollisionShape& s : robot.links[static_cast<std::size_t>(j.child_link)].shapes) {
      ToolBox b = bounding_box(s);
      b.pose = hand_in_gripper * widest(j) * b.pose;
      out.parts.push_back(b);
    }
  }
  if (held) out.held = held_box_in_grip(robot, *held, tcp_link);
  return out;
}

}  // namespace mimic::robot
