#include "core/geometry/camera.hpp"

#include <cmath>
#include <numbers>

namespace mimic {
namespace {
double rad(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

Vec3 FovCamera::deproject(double xp, double yp, double d) const {
  const double X = width, Y = height;
  return Vec3(d * std::tan(((xp - X / 2) / X) * rad(fov_x_deg)),
              -d * std::tan(((yp - Y / 2) / Y) * rad(fov_y_deg)), mount_height - d);
}

Eigen::Vector2d FovCamera::project(const Vec3& p) const {
  const double d = mount_height - p.z();
  const double X = width, Y = height;
  return {X / 2 + X * std::atan(p.x() / d) / rad(fov_x_deg),
          Y / 2 - Y * std::atan(p.y() / d) / rad(fov_y_deg)};
}

Eigen::Vector2d BrownConrady::distort(const Eigen::Vector2d& n) const {
  const double x = n.x(), y = n.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

Eigen::Vector2d BrownConrady::undistort(const Eigen::Vector2d& d) const {
  Eigen::Vector2d n = d;
  for (int i = 0; i < 20; ++i) {
    const double x = n.x(), y = n.y(), r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double dy = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    const Eigen::Vector2d next((d.x() - dx) / radial, (d.y() - dy) / radial);
    const bool converged = (next - n).squaredNorm() < 1e-24;
    n = next;
    if (converged) break;
  }
  return n;
}

Vec3 PinholeCamera::deproject(double xp, double yp, double depth) const {
  Eigen::Vector2d n((xp - cx) / fx, (yp - cy) / fy);
  if (!distortion.is_zero()) n = distortion.inverse ? distortion.distort(n) : distortion.undistort(n);
  return Vec3(n.x() * depth, n.y() * depth, depth);
}

Eigen::Vector2d PinholeCamera::project(const Vec3& p) const {
  Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  if (!distortion.is_zero()) n = distortion.inverse ? distortion.undistort(n) : distortion.distort(n);
  return {fx * n.x() + cx, fy * n.y() + cy};
}

Vec3 CameraModel::to_base(double xp, double yp, double depth) const {
  const Vec3 p = std::visit([&](const auto& cam) { return cam.deproject(xp, yp, depth); },
                            intrinsics);
  return camera_to_base * p;
}

Vec3 CameraModel::optical(double xp, double yp, double depth) const {
  if (const auto* fov = std::get_if<FovCamera>(&intrinsics)) {
    const Vec3 table = fov->deproject(xp, yp, depth);
    return {table.x(), -table.y(), depth};  // y down the image, z along the view
  }
  return std::get<PinholeCamera>(intrinsics).deproject(xp, yp, depth);
}

Vec3 CameraModel::base_from_optical(const Vec3& p) const {
  if (const auto* fov = std::get_if<FovCamera>(&intrinsics))
    return camera_to_base * Vec3(p.x(), -p.y(), fov->mount_height - p.z());  // a half turn about x
  return camera_to_base * p;
}

Eigen::Vector2d CameraModel::pixel_of(const Vec3& base) const {
  const Vec3 p = camera_to_base.inverse() * base;
  return std::visit([&](const auto& cam) { return cam.project(p); }, intrinsics);
}

int CameraModel::width() const {
  return std::visit([](const auto& cam) { return cam.width; }, intrinsics);
}
int CameraModel::height() const {
  return std::visit([](const auto& cam) { return cam.height; }, intrinsics);
}

}  // namespace mimic
