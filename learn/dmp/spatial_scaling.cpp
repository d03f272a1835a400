#include "learn/dmp/spatial_scaling.hpp"

#include <cmath>
#include <numbers>
#include <optional>

namespace mimic {

namespace {

// The frame whose x axis is v's direction and whose y axis is horizontal (a heading, then an
// elevation: no roll); none for a vertical v, whose heading is undefined.
std::optional<Mat3> level_frame(const Vec3& v) {
  const Vec3 x = v.normalized();
  Vec3 y = Vec3::UnitZ().cross(x);
  if (y.norm() < 1e-6) return std::nullopt;
  y.normalize();
  Mat3 f;
  f << x, y, x.cross(y);
  return f;
}

}  // namespace

Mat3 rotation_onto(const Vec3& a, const Vec3& b) {
  const auto fa = level_frame(a), fb = level_frame(b);
  if (fa && fb) return *fb * fa->transpose();
  // A vertical vector has no heading: the smallest rotation, a half turn about x if opposite.
  const Vec3 u = a.normalized(), v = b.normalized();
  if (u.dot(v) > -1 + 1e-9) return Quat::FromTwoVectors(u, v).toRotationMatrix();
  return Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
}

SpatialScaling spatial_scaling(const Vec3& demo_vector, double extent, const Vec3& new_vector) {
  SpatialScaling out;
  const double a = demo_vector.norm(), b = new_vector.norm();
  if (a > 1e-9 && a >= kMinGoalVectorShare * extent) {
    if (b > 1e-12) {
      out.rotation = rotation_onto(demo_vector, new_vector);
      out.transform = (b / a) * out.rotation;
      const double level = 1e-6;
      if (demo_vector.head<2>().norm() > level * a && new_vector.head<2>().norm() > level * b)
        out.heading = Eigen::AngleAxisd(std::atan2(new_vector.y(), new_vector.x()) - std::atan2(demo_vector.y(), demo_vector.x()),
                                        Vec3::UnitZ()).toRotationMatrix();
    } else {
      out.transform = Mat3::Zero();
    }
  }
  out.residual = new_vector - out.transform * demo_vector;
  return out;
}

}  // namespace mimic
