#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "core/geometry/camera.hpp"

using namespace mimic;

TEST(Camera, FovModelIsThePapersEquationWithYUpTheImage) {
  const FovCamera cam;  // H = 1.0 m, 69 x 42 deg, 640 x 480
  const double d = 0.8, xp = 500, yp = 100;
  const double deg = std::numbers::pi / 180;
  const Vec3 p = cam.deproject(xp, yp, d);
  EXPECT_DOUBLE_EQ(p.x(), d * std::tan(((xp - 320) / 640) * 69 * deg));
  EXPECT_DOUBLE_EQ(p.y(), -d * std::tan(((yp - 240) / 480) * 42 * deg));  // the print's sign negated
  EXPECT_GT(p.y(), 0);  // a pixel above the image centre lies toward +y
  EXPECT_DOUBLE_EQ(p.z(), 1.0 - d);
  // Image centre: straight below the camera.
  EXPECT_NEAR(cam.deproject(320, 240, 1.0).norm(), 0, 1e-15);
  // Hand-computed: pixel (640, 480) edge at 1 m depth: tan(34.5 deg), -tan(21 deg).
  const Vec3 corner = cam.deproject(640, 480, 1.0);
  EXPECT_NEAR(corner.x(), 0.6873, 1e-4);
  EXPECT_NEAR(corner.y(), -0.3839, 1e-4);
}

TEST(Camera, FovFrameIsRightHandedAndRoundTrips) {
  CameraModel model;  // the FOV model, table frame = base frame
  const FovCamera cam;
  // A known 3D point -> pixels -> 3D again (depth is H - z).
  for (const Vec3& p : {Vec3(0.12, -0.07, 0.15), Vec3(-0.2, 0.1, 0.3), Vec3(0.05, 0.18, 0.0)}) {
    const Eigen::Vector2d px = cam.project(p);
    EXPECT_NEAR((model.to_base(px.x(), px.y(), 1.0 - p.z()) - p).norm(), 0, 1e-12);
    // Through the optical frame (where the hand is fit) to the same point.
    EXPECT_NEAR((model.base_from_optical(model.optical(px.x(), px.y(), 1.0 - p.z())) - p).norm(), 0, 1e-12);
  }
  // The optical frame (x right, y down the image, z along the view) is right-handed, and its map
  // to the table frame is a rotation, not a mirror: it keeps x cross y = z.
  const Vec3 o = model.base_from_optical(Vec3(0, 0, 0.5));
  const Vec3 ex = model.base_from_optical(Vec3(1, 0, 0.5)) - o, ey = model.base_from_optical(Vec3(0, 1, 0.5)) - o,
             ez = model.base_from_optical(Vec3(0, 0, 1.5)) - o;
  EXPECT_NEAR((ex.cross(ey) - ez).norm(), 0, 1e-12);
  // Pixels to the right and up the image are +x and +y at the table: z = x cross y points up.
  const Vec3 centre = model.to_base(320, 240, 0.8), right = model.to_base(420, 240, 0.8),
             up = model.to_base(320, 140, 0.8);
  EXPECT_GT((right - centre).cross(up - centre).z(), 0);
}

TEST(Camera, PinholeWithoutDistortion) {
  PinholeCamera cam{615.0, 616.0, 320.5, 240.5, 640, 480, {}};
  const Vec3 p = cam.deproject(400, 100, 0.5);
  EXPECT_DOUBLE_EQ(p.x(), (400 - 320.5) * 0.5 / 615.0);
  EXPECT_DOUBLE_EQ(p.y(), (100 - 240.5) * 0.5 / 616.0);
  EXPECT_DOUBLE_EQ(p.z(), 0.5);
}

TEST(Camera, BrownConradyUndistortInvertsDistort) {
  const BrownConrady dist{0.12, -0.25, 0.001, -0.0015, 0.08};
  for (double x = -0.5; x <= 0.5; x += 0.1)
    for (double y = -0.4; y <= 0.4; y += 0.1) {
      const Eigen::Vector2d n(x, y);
      EXPECT_NEAR((dist.undistort(dist.distort(n)) - n).norm(), 0, 1e-10);
    }
  PinholeCamera cam{600, 600, 320, 240, 640, 480, dist};
  const Vec3 p(0.1, -0.05, 0.7);
  const Eigen::Vector2d px = cam.project(p);
  EXPECT_NEAR((cam.deproject(px.x(), px.y(), 0.7) - p).norm(), 0, 1e-9);
}

TEST(Camera, CameraToBaseTransformApplies) {
  CameraModel model;
  model.intrinsics = PinholeCamera{600, 600, 320, 240, 640, 480, {}};
  // Camera 1 m above the base origin looking straight down: camera z = base -z.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T.translation() = Vec3(0.5, 0, 1.0);
  model.camera_to_base = T;
  const Vec3 p = model.to_base(320, 240, 0.9);
  EXPECT_NEAR((p - Vec3(0.5, 0, 0.1)).norm(), 0, 1e-12);
  EXPECT_EQ(model.width(), 640);
}

TEST(Camera, PixelOfInvertsToBaseForBothModels) {
  // The overlay of a track on its frames (GET /v1/demos/{id}/frames/{n}) stands on this.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.4, Vec3(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
  T.translation() = Vec3(0.2, -0.1, 0.9);
  for (const bool pinhole : {false, true}) {
    CameraModel model;
    if (pinhole) model.intrinsics = PinholeCamera{600, 605, 318, 242, 640, 480, {0.1, -0.2, 0.001, 0.0005, 0.05}};
    model.camera_to_base = T;
    for (const auto& [xp, yp, d] : {std::tuple{100.0, 50.0, 0.6}, {320.0, 240.0, 0.8}, {600.5, 470.25, 0.45}}) {
      const Eigen::Vector2d px = model.pixel_of(model.to_base(xp, yp, d));
      EXPECT_NEAR(px.x(), xp, 1e-6) << (pinhole ? "pinhole" : "fov");
      EXPECT_NEAR(px.y(), yp, 1e-6) << (pinhole ? "pinhole" : "fov");
    }
  }
}
