// Obstacles as values: their JSON (every field named in its errors), the signed distance from a
// point (exact, numbered cases), and from a box (a lower bound: never more than the distance of
// any point of the box, checked on random boxes against dense samples of their surface, and
// exact for face contacts).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "core/error.hpp"
#include "core/json/json_obstacle.hpp"
#include "core/obstacles/obstacle_distance.hpp"

namespace mimic {
namespace {

using nlohmann::json;

Obstacle sphere(Vec3 c, double r) {
  Obstacle o;
  o.shape = Obstacle::Shape::sphere;
  o.centre = c;
  o.radius = r;
  return o;
}
Obstacle box(Vec3 c, Vec3 size, double yaw = 0) {
  Obstacle o;
  o.shape = Obstacle::Shape::box;
  o.centre = c;
  o.half_extents = 0.5 * size;
  o.yaw = yaw;
  return o;
}
Obstacle cylinder(Vec3 c, double r, double h) {
  Obstacle o;
  o.shape = Obstacle::Shape::cylinder;
  o.centre = c;
  o.radius = r;
  o.half_height = 0.5 * h;
  return o;
}

std::string field_of(const json& j) {
  try {
    obstacles_from_json(j);
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(Obstacles, JsonRoundTripsEveryShape) {
  const json in = json::parse(R"([
    {"name": "cup", "shape": "cylinder", "position": [0.5, 0.1, 0.06], "radius": 0.04, "height": 0.12, "margin": 0.03},
    {"shape": "sphere", "position": [0.4, -0.2, 0.3], "radius": 0.05},
    {"shape": "box", "position": [0.6, 0, 0.1], "size": [0.1, 0.2, 0.3], "yaw": 0.5, "frame": "base"}])");
  const std::vector<Obstacle> o = obstacles_from_json(in);
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].name, "cup");
  EXPECT_EQ(o[0].shape, Obstacle::Shape::cylinder);
  EXPECT_DOUBLE_EQ(o[0].half_height, 0.06);
  EXPECT_DOUBLE_EQ(o[0].margin, 0.03);
  EXPECT_DOUBLE_EQ(o[1].margin, Obstacle::kDefaultMargin);
  EXPECT_DOUBLE_EQ(o[2].half_extents.z(), 0.15);
  EXPECT_DOUBLE_EQ(o[2].yaw, 0.5);
  const std::vector<Obstacle> back = obstacles_from_json(obstacles_to_json(o));
  for (std::size_t i = 0; i < o.size(); ++i) {
    EXPECT_EQ(back[i].shape, o[i].shape);
    EXPECT_EQ(back[i].centre, o[i].centre);
    EXPECT_EQ(back[i].half_extents, o[i].half_extents);
    EXPECT_EQ(back[i].radius, o[i].radius);
    EXPECT_EQ(back[i].half_height, o[i].half_height);
    EXPECT_EQ(back[i].margin, o[i].margin);
  }
  EXPECT_EQ(obstacle_label(o, 0), "cup");
  EXPECT_EQ(obstacle_label(o, 1), "obstacles[1]");
}

TEST(Obstacles, BadFieldsAreNamed) {
  EXPECT_EQ(field_of(json::object()), "obstacles");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "cone", "position": [0,0,0]}])")), "obstacles[0].shape");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "sphere", "position": [0,0,0], "radius": -1}])")), "obstacles[0].radius");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "sphere", "position": [0,0], "radius": 1}])")), "obstacles[0].position");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "sphere", "radius": 1}])")), "obstacles[0].position");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "box", "position": [0,0,0], "size": [1, 0, 1]}])")), "obstacles[0].size");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "box", "position": [0,0,0], "radius": 1}])")), "obstacles[0].radius");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "cylinder", "position": [0,0,0], "radius": 0.1}])")), "obstacles[0].height");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "sphere", "position": [0,0,0], "radius": 0.1, "margin": 2}])")), "obstacles[0].margin");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "sphere", "position": [0,0,0], "radius": 0.1, "frame": "world"}])")), "obstacles[0].frame");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "sphere", "position": [0,0,0], "radius": 0.1, "colour": 1}])")), "obstacles[0].colour");
  EXPECT_EQ(field_of(json::parse(R"([{"shape": "sphere", "position": [0,0,0], "radius": 0.1}, 3])")), "obstacles[1]");
  json many = json::array();
  for (std::size_t i = 0; i <= kMaxObstacles; ++i) many.push_back(json::parse(R"({"shape": "sphere", "position": [0,0,0], "radius": 0.1})"));
  EXPECT_EQ(field_of(many), "obstacles");
}

// Numbered cases: the exact signed distance and its direction.
TEST(Obstacles, PointDistanceIsExact) {
  const Obstacle s = sphere({1, 0, 0}, 0.5);
  EXPECT_NEAR(point_distance(s, {3, 0, 0}).distance, 1.5, 1e-12);
  EXPECT_NEAR(point_distance(s, {1, 0.2, 0}).distance, -0.3, 1e-12);
  EXPECT_TRUE(point_distance(s, {3, 0, 0}).direction.isApprox(Vec3::UnitX()));
  const Obstacle b = box({0, 0, 0}, {2, 4, 6});
  EXPECT_NEAR(point_distance(b, {2, 0, 0}).distance, 1, 1e-12);
  EXPECT_NEAR(point_distance(b, {2, 3, 0}).distance, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(point_distance(b, {0, 0, 2.5}).distance, -0.5, 1e-12);
  EXPECT_TRUE(point_distance(b, {0, 0, 2.5}).direction.isApprox(Vec3::UnitZ()));
  const Obstacle turned = box({0, 0, 0}, {2, 4, 6}, std::numbers::pi / 2);  // x side now along y
  EXPECT_NEAR(point_distance(turned, {0, 2, 0}).distance, 1, 1e-12);
  EXPECT_NEAR(point_distance(turned, {3, 0, 0}).distance, 1, 1e-12);
  const Obstacle c = cylinder({0, 0, 0.06}, 0.04, 0.12);
  EXPECT_NEAR(point_distance(c, {0.1, 0, 0.06}).distance, 0.06, 1e-12);
  EXPECT_NEAR(point_distance(c, {0, 0, 0.2}).distance, 0.08, 1e-12);
  EXPECT_NEAR(point_distance(c, {0.07, 0, 0.16}).distance, 0.05, 1e-12);
  EXPECT_NEAR(point_distance(c, {0.03, 0, 0.06}).distance, -0.01, 1e-12);
  EXPECT_TRUE(point_distance(c, {0, 0, 0.2}).direction.isApprox(Vec3::UnitZ()));
}

TEST(Obstacles, BoxDistanceIsExactForFaceContacts) {
  OrientedBox b;
  b.half_extents = {0.05, 0.1, 0.02};
  b.centre = {0, 0, 0.2};
  // Flat over the cup: the box's bottom 0.18 above the cup's top 0.12.
  EXPECT_NEAR(box_distance(b, cylinder({0, 0, 0.06}, 0.04, 0.12)).distance, 0.06, 1e-9);
  EXPECT_NEAR(box_distance(b, box({0, 0, 0.05}, {0.2, 0.2, 0.1})).distance, 0.08, 1e-9);
  EXPECT_NEAR(box_distance(b, sphere({0, 0, 0}, 0.1)).distance, 0.08, 1e-9);
  // Beside the cup: the box's side x = 0.05 from the cylinder's side x = 0.15 - 0.04.
  b.centre = {0.15 - 0.04 - 0.05 - 0.03, 0, 0.06};
  EXPECT_NEAR(box_distance(b, cylinder({0.15, 0, 0.06}, 0.04, 0.12)).distance, 0.03, 1e-6);
  // Overlapping: negative.
  b.centre = {0, 0, 0.1};
  EXPECT_LT(box_distance(b, cylinder({0, 0, 0.06}, 0.04, 0.12)).distance, 0);
}

// Randomized: the bound never exceeds the distance of any point sampled on the box's surface,
// and is near it (within a tenth of the distance plus the sampling's spacing) on most boxes.
TEST(Obstacles, BoxDistanceNeverExceedsTheTrueDistance) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> u(-1, 1);
  int near = 0;
  const int cases = 400;
  for (int k = 0; k < cases; ++k) {
    OrientedBox b;
    b.centre = 0.3 * Vec3(u(rng), u(rng), u(rng));
    b.rotation = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    b.half_extents = Vec3(0.01 + 0.05 * std::abs(u(rng)), 0.01 + 0.05 * std::abs(u(rng)), 0.01 + 0.05 * std::abs(u(rng)));
    Obstacle o;
    switch (k % 3) {
      case 0: o = sphere(0.1 * Vec3(u(rng), u(rng), u(rng)), 0.02 + 0.05 * std::abs(u(rng))); break;
      case 1: o = box(0.1 * Vec3(u(rng), u(rng), u(rng)), Vec3(0.02, 0.02, 0.02) + 0.1 * Vec3(std::abs(u(rng)), std::abs(u(rng)), std::abs(u(rng))), 3 * u(rng)); break;
      default: o = cylinder(0.1 * Vec3(u(rng), u(rng), u(rng)), 0.02 + 0.05 * std::abs(u(rng)), 0.04 + 0.1 * std::abs(u(rng))); break;
    }
    const double bound = box_distance(b, o).distance;
    double sampled = 1e9;
    const int n = 12;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        for (int f = 0; f < 6; ++f) {
          Vec3 q;
          const int axis = f / 2;
          q[axis] = (f % 2 ? 1 : -1) * b.half_extents[axis];
          q[(axis + 1) % 3] = (2.0 * i / n - 1) * b.half_extents[(axis + 1) % 3];
          q[(axis + 2) % 3] = (2.0 * j / n - 1) * b.half_extents[(axis + 2) % 3];
          sampled = std::min(sampled, point_distance(o, b.centre + b.rotation * q).distance);
        }
    if (sampled <= 0) continue;  // overlapping: only the sign is checked below
    EXPECT_LE(bound, sampled + 1e-9) << "case " << k;
    if (bound >= sampled - 0.1 * sampled - 0.01) ++near;
  }
  EXPECT_GT(near, cases / 2);
}

TEST(Obstacles, OverlapIsNegative) {
  OrientedBox b;
  b.half_extents = {0.02, 0.02, 0.02};
  for (const Obstacle& o : {sphere({0, 0, 0}, 0.05), box({0.01, 0, 0}, {0.1, 0.1, 0.1}, 0.3), cylinder({0, 0.03, 0}, 0.02, 0.3)})
    EXPECT_LT(box_distance(b, o).distance, 0) << shape_name(o.shape);
}

}  // namespace
}  // namespace mimic
