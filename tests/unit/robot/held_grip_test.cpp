// Where the held object is held (robot/held_grip.hpp): every place a grasp can hold it,
// from the Panda's description. Checked against the description's own numbers (robot/panda.urdf:
// fingers from z_hand 0.0584, pads down to 0.1129, palm face at 0.0575, the TCP at 0.1034) and
// against a grasp: an object of the held size placed anywhere it touches the fingers and stays
// below the palm lies inside the box.
#include <gtest/gtest.h>

#include "robot/gripper_shape.hpp"
#include "robot/held_grip.hpp"
#include "robot/tool_frame.hpp"

namespace mimic::robot {
namespace {

// The box's extent along the TCP's approach ([top, bottom], + toward the fingertips) and its
// sides across, in the TCP frame.
struct InTcp {
  double top, bottom;
  Vec3 half;
};
InTcp in_tcp(const ToolBox& b) {
  const Eigen::Isometry3d tcp(tcp_in_gripper());
  const Eigen::Isometry3d at = tcp.inverse() * b.pose;
  EXPECT_TRUE(at.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(at.translation().x(), 0, 1e-12);
  EXPECT_NEAR(at.translation().y(), 0, 1e-12);
  return {at.translation().z() - b.half_extents.z(), at.translation().z() + b.half_extents.z(), b.half_extents};
}

TEST(HeldGrip, ThePandasBoxSpansEveryPlaceTheSpongeCanHang) {
  const Vec3 sponge(0.09, 0.06, 0.04);
  const InTcp box = in_tcp(held_box_in_grip(panda_description(), sponge));
  const double palm = 0.0575 - 0.1034, fingers_top = 0.0584 - 0.1034, pads_bottom = 0.0584 + 0.04525 + 0.00925 - 0.1034;
  // Its top against the palm (the sponge is taller than the fingers' reach above the palm's gap),
  // its bottom a sponge's height below the fingertips: it hangs by its top edge there.
  EXPECT_NEAR(box.top, std::max(palm, fingers_top - sponge.z()), 1e-9);
  EXPECT_NEAR(box.bottom, pads_bottom + sponge.z(), 1e-9);
  EXPECT_NEAR(box.half.x(), 0.045, 1e-12);
  EXPECT_NEAR(box.half.y(), 0.03, 1e-12);
  // Every grasp: the sponge's top from the palm down to the pads' bottom (it touches them).
  for (double top = palm; top <= pads_bottom; top += 0.001) {
    EXPECT_GE(top, box.top - 1e-12);
    EXPECT_LE(top + sponge.z(), box.bottom + 1e-12);
  }
  // The scene's sponge (sim/scene.cpp) hangs up to 17 mm below the TCP: inside.
  EXPECT_GE(box.bottom, 0.017 + 0.5 * sponge.z());
}

TEST(HeldGrip, AThinObjectHangsWithinAThinnerBox) {
  // A sheet thinner than the 0.9 mm between the palm's face and the fingers' top sits no higher
  // than its own thickness above them: the box is the fingers' span grown by it each way.
  const Vec3 sheet(0.05, 0.01, 0.0005);
  const InTcp box = in_tcp(held_box_in_grip(panda_description(), sheet));
  EXPECT_NEAR(box.top, 0.0584 - 0.1034 - 0.0005, 1e-9);
  EXPECT_NEAR(box.bottom, 0.0584 + 0.04525 + 0.00925 - 0.1034 + 0.0005, 1e-9);
}

TEST(HeldGrip, TheGripperShapeHoldsItThere) {
  const GripperShape shape = gripper_shape(panda_description(), default_held_size());
  ASSERT_TRUE(shape.held);
  const ToolBox expected = held_box_in_grip(panda_description(), default_held_size());
  EXPECT_TRUE(shape.held->pose.isApprox(expected.pose));
  EXPECT_TRUE(shape.held->half_extents.isApprox(expected.half_extents));
  EXPECT_FALSE(gripper_shape(panda_description(), std::nullopt).held);
}

}  // namespace
}  // namespace mimic::robot
