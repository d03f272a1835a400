#pragma once
// Camera models: pixel + depth -> 3D point in the robot base frame.
//
// FovCamera is the paper's angular model (docs/paper-fidelity.md, row (5)):
//   x = d tan(((x_p - X/2) / X) theta_x), y = -d tan(((y_p - Y/2) / Y) theta_y), z = H - d,
// table-frame coordinates under a camera looking down: x right, y toward the top of the image,
// z up. The print has +y toward the bottom of the image, which with z up is a left-handed frame
// (a mirror image: no camera_to_base rotation could undo it), so y is negated.
// PinholeCamera is the model a real deployment wants: intrinsics and optional Brown-Conrady
// distortion, producing camera-frame points (x right, y down, z forward).
// Either is followed by the camera-to-base transform (identity by default).
#include <variant>

#include "core/geometry/types.hpp"

namespace mimic {

struct FovCamera {
  double mount_height = 1.0;   // H, metres above the table
  double fov_x_deg = 69.0;     // theta_x
  double fov_y_deg = 42.0;     // theta_y
  int width = 640;             // X
  int height = 480;            // Y
  Vec3 deproject(double xp, double yp, double depth) const;
  // Inverse of deproject: pixel of a table-frame point (for synthesis and tests).
  Eigen::Vector2d project(const Vec3& p) const;
};

struct BrownConrady {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  // librealsense's "Inverse Brown Conrady" (its colour streams): the polynomial maps distorted
  // to undistorted coordinates, so deprojection applies it and projection inverts it.
  bool inverse = false;
  bool is_zero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  // Distorts normalized image coordinates (OpenCV's convention).
  Eigen::Vector2d distort(const Eigen::Vector2d& n) const;
  // Inverts distort by fixed-point iteration (as OpenCV's undistortPoints does).
  Eigen::Vector2d undistort(const Eigen::Vector2d& d) const;
};

struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  BrownConrady distortion;
  Vec3 deproject(double xp, double yp, double depth) const;
  Eigen::Vector2d project(const Vec3& p) const;
};

struct CameraModel {
  std::variant<FovCamera, PinholeCamera> intrinsics = FovCamera{};
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();

  // Pixel (x right, y down, in pixels; pixel centres at i + 0.5) with depth in metres.
  Vec3 to_base(double xp, double yp, double depth) const;
  // The same point in the camera's optical frame (x right, y down, z forward along the optical
  // axis, z = depth), where MediaPipe's world landmarks are expressed; base_from_optical takes it
  // on to the base frame (for the FOV model through its table frame, z = H - depth).
  Vec3 optical(double xp, double yp, double depth) const;
  Vec3 base_from_optical(const Vec3& p) const;
  // Inverse of to_base: the pixel a base-frame point is seen at (for overlays of a track).
  Eigen::Vector2d pixel_of(const Vec3& base) const;
  int width() const;
  int height() const;
};

}  // namespace mimic
