// The Panda's gripper as obstacles see it (robot/gripper_shape.hpp): its hand and finger boxes
// from the URDF, where the TCP and the served gripper frame put them, and the held box while
// closed.
#include <gtest/gtest.h>

#include "robot/gripper_shape.hpp"
#include "robot/tool_frame.hpp"

namespace mimic::robot {
namespace {

// The served orientation whose TCP points straight down (the ready pose: R_tcp = diag(1, -1, -1)).
Quat pointing_down() {
  Eigen::Matrix3d tcp = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return gripper_from_tcp(Quat(tcp));
}

TEST(GripperShape, ThePandasHandAndFingersFromItsDescription) {
  const GripperShape g = gripper_shape(panda_description(), default_held_size());
  ASSERT_EQ(g.parts.size(), 5u);  // the hand's box, two boxes per finger
  ASSERT_TRUE(g.held);
  std::vector<OrientedBox> boxes;
  g.place({0.5, 0, 0.3}, pointing_down(), false, boxes);
  ASSERT_EQ(boxes.size(), 5u);
  // The hand box: centre 0.1034 - 0.03 above the TCP, 0.2 m wide along the fingers' line (y of
  // the hand, TCP y), 0.055 high.
  const OrientedBox& hand = boxes[0];
  EXPECT_TRUE(hand.centre.isApprox(Vec3(0.5, 0, 0.3 + 0.0734), 1e-9)) << hand.centre.transpose();
  const Vec3 extent = (hand.rotation * hand.half_extents.asDiagonal()).cwiseAbs().rowwise().sum();
  EXPECT_NEAR(extent.y(), 0.1, 1e-9);
  EXPECT_NEAR(extent.z(), 0.0275, 1e-9);
  // The fingertips (the pad boxes) reach down to the TCP's height within a centimetre, and at
  // their widest stand 4 cm either side of it.
  double lowest = 1, widest = 0;
  for (std::size_t i = 1; i < boxes.size(); ++i) {
    const Vec3 e = (boxes[i].rotation * boxes[i].half_extents.asDiagonal()).cwiseAbs().rowwise().sum();
    lowest = std::min(lowest, boxes[i].centre.z() - e.z());
    widest = std::max(widest, std::abs(boxes[i].centre.y()) + e.y());
  }
  EXPECT_NEAR(lowest, 0.3 + 0.1034 - 0.0584 - 0.04525 - 0.00925, 1e-9);
  EXPECT_NEAR(widest, 0.04 + 0.0076 + 0.0076, 1e-3);
  // Closed: the held sponge too, its long side along the TCP's x, from the palm's face
  // (0.1034 - 0.0575 above the TCP) down to a sponge's height below the fingertips
  // (robot/held_grip.hpp).
  g.place({0.5, 0, 0.3}, pointing_down(), true, boxes);
  ASSERT_EQ(boxes.size(), 6u);
  const Vec3 held = (boxes[5].rotation * boxes[5].half_extents.asDiagonal()).cwiseAbs().rowwise().sum();
  EXPECT_NEAR(boxes[5].centre.z() + held.z(), 0.3 + 0.1034 - 0.0575, 1e-9);
  EXPECT_NEAR(boxes[5].centre.z() - held.z(), lowest - 0.04, 1e-9);
  EXPECT_TRUE(boxes[5].centre.head<2>().isApprox(Eigen::Vector2d(0.5, 0), 1e-9)) << boxes[5].centre.transpose();
  EXPECT_NEAR(held.x(), 0.045, 1e-9);
  EXPECT_NEAR(held.y(), 0.03, 1e-9);
  EXPECT_GT(g.reach(), 0.1);
  EXPECT_LT(g.reach(), 0.2);
}

TEST(GripperShape, NothingHeldWhenAskedSo) {
  const GripperShape g = gripper_shape(panda_description(), std::nullopt);
  EXPECT_FALSE(g.held);
  std::vector<OrientedBox> boxes;
  g.place(Vec3::Zero(), Quat::Identity(), true, boxes);
  EXPECT_EQ(boxes.size(), 5u);
  EXPECT_THROW(gripper_shape(panda_description(), std::nullopt, "no_such_link"), std::runtime_error);
}

}  // namespace
}  // namespace mimic::robot
