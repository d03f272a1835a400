// An obstacle's extent (core/obstacles/obstacle_extent.hpp): its half width along a direction and
// its level radius, for each shape against values worked by hand, and a box's half width the
// largest reach of its corners along random directions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/obstacles/obstacle_extent.hpp"

namespace mimic {
namespace {

constexpr double kTight = 1e-15;

Obstacle shaped(Obstacle::Shape shape) {
  Obstacle o;
  o.shape = shape;
  o.centre = Vec3(0.5, -0.2, 0.1);  // the extents are about the centre: it must not matter
  return o;
}

const Vec3 kSlant(0.6, 0, 0.8);  // a unit direction rising at atan(4/3)

TEST(ObstacleExtent, SphereIsItsRadiusEveryWay) {
  Obstacle o = shaped(Obstacle::Shape::sphere);
  o.radius = 0.05;
  EXPECT_EQ(half_width(o, Vec3::UnitZ()), 0.05);
  EXPECT_EQ(half_width(o, kSlant), 0.05);
  EXPECT_EQ(level_radius(o), 0.05);
}

TEST(ObstacleExtent, BoxSumsItsHalfSidesAlongTheDirection) {
  Obstacle o = shaped(Obstacle::Shape::box);
  o.half_extents = Vec3(0.1, 0.2, 0.3);
  EXPECT_NEAR(half_width(o, Vec3::UnitX()), 0.1, kTight);
  EXPECT_NEAR(half_width(o, kSlant), 0.6 * 0.1 + 0.8 * 0.3, kTight);  // 0.30
  // Turned 30 degrees: x reaches cos 30 of the first half side and sin 30 of the second.
  o.yaw = std::numbers::pi / 6;
  EXPECT_NEAR(half_width(o, Vec3::UnitX()), 0.1 * std::sqrt(3.0) / 2 + 0.2 * 0.5, kTight);  // 0.1866
  EXPECT_NEAR(half_width(o, Vec3::UnitY()), 0.1 * 0.5 + 0.2 * std::sqrt(3.0) / 2, kTight);  // 0.2232
  // A yaw leaves the height alone: up and down, the half height.
  o.yaw = -2.5;
  EXPECT_NEAR(half_width(o, Vec3::UnitZ()), 0.3, kTight);
  EXPECT_NEAR(half_width(o, -Vec3::UnitZ()), 0.3, kTight);
  // Level: the half diagonal in plan (a 3-4-5 triangle), whatever the yaw.
  o.half_extents = Vec3(0.3, 0.4, 0.1);
  EXPECT_NEAR(level_radius(o), 0.5, kTight);
  o.yaw = 0;
  EXPECT_NEAR(level_radius(o), 0.5, kTight);
}

TEST(ObstacleExtent, CylinderAddsItsRadiusAcrossAndHalfHeightAlong) {
  Obstacle o = shaped(Obstacle::Shape::cylinder);
  o.radius = 0.04;
  o.half_height = 0.06;
  EXPECT_EQ(half_width(o, Vec3::UnitZ()), 0.06);
  EXPECT_EQ(half_width(o, Vec3::UnitX()), 0.04);
  EXPECT_NEAR(half_width(o, kSlant), 0.6 * 0.04 + 0.8 * 0.06, kTight);               // 0.072
  EXPECT_NEAR(half_width(o, Vec3(0, -0.8, 0.6)), 0.8 * 0.04 + 0.6 * 0.06, kTight);  // 0.068
  EXPECT_EQ(level_radius(o), 0.04);
}

// The support's definition, checked on random boxes: the farthest corner along n.
TEST(ObstacleExtent, BoxHalfWidthIsItsFarthestCorner) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> side(0.01, 0.5), angle(-7, 7), unit(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Obstacle o = shaped(Obstacle::Shape::box);
    o.half_extents = Vec3(side(rng), side(rng), side(rng));
    o.yaw = angle(rng);
    const Vec3 n = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    double farthest = -1;
    for (int corner = 0; corner < 8; ++corner) {
      const double x = (corner & 1 ? 1 : -1) * o.half_extents.x(), y = (corner & 2 ? 1 : -1) * o.half_extents.y();
      const Vec3 turned(c * x - s * y, s * x + c * y, (corner & 4 ? 1 : -1) * o.half_extents.z());  // by the yaw
      farthest = std::max(farthest, n.dot(turned));
    }
    EXPECT_NEAR(half_width(o, n), farthest, 1e-12) << trial;
    // And the level radius bounds every level direction's half width.
    const Vec3 level = Vec3(n.x(), n.y(), 0).normalized();
    EXPECT_LE(half_width(o, level), level_radius(o) + 1e-12) << trial;
  }
}

}  // namespace
}  // namespace mimic
