// Depth-to-colour alignment: a step in a depth plane lands where the extrinsics put it.
#include <gtest/gtest.h>

#include "learn/recording/depth_align.hpp"

namespace mimic::recording {
namespace {

PinholeCamera camera(int w, int h, double f) {
  PinholeCamera c;
  c.fx = c.fy = f, c.cx = w / 2.0, c.cy = h / 2.0, c.width = w, c.height = h;
  return c;
}

TEST(DepthAlign, ShiftsByTheBaselineAndKeepsTheNearerDepth) {
  // Depth: 1.000 m everywhere, a 0.500 m square at depth pixels x 40..49, y 30..39.
  DepthImage d;
  d.width = 80, d.height = 60;
  d.data.assign(80 * 60, 1000);
  for (int y = 30; y < 40; ++y)
    for (int x = 40; x < 50; ++x) d.data[y * 80 + x] = 500;
  // Colour: twice the resolution and focal length; 2 cm baseline along x.
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.02, 0, 0);
  const auto out = align_depth_to_color(d, camera(80, 60, 50), camera(160, 120, 100), t, 0.001);
  ASSERT_EQ(out.width, 160);
  // At 0.5 m the square moves by f t / z = 100 * 0.02 / 0.5 = 4 colour px; the background (1 m)
  // by 2 px. The square's centre: depth (45, 35) -> colour (2 * 45 + 4, 2 * 35) = (94, 70).
  EXPECT_EQ(out.data[70 * 160 + 94], 500);
  EXPECT_EQ(out.data[70 * 160 + 102], 500);  // its right edge, 2 * 49.5 + 4 = 103
  EXPECT_EQ(out.data[70 * 160 + 106], 1000);
  // Left of the square, colour pixels the square's own footprint leaves are background.
  EXPECT_EQ(out.data[70 * 160 + 80], 1000);
  // Holes stay holes: no depth pixel maps onto the colour image's first columns here.
  EXPECT_EQ(out.data[70 * 160 + 0], 0);
}

}  // namespace
}  // namespace mimic::recording
