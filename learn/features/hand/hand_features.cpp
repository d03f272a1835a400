#include "learn/features/hand/hand_features.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace mimic {
using namespace landmark;

EulerYpr paper_orientation(const Landmarks3D& p) {
  const Vec3& t = p[thumb_tip];
  const Vec3& i = p[index_tip];
  const Vec3& w = p[wrist];
  EulerYpr e;
  e.yaw = std::atan2(i.x() - t.x(), t.y() - i.y());
  e.pitch = std::atan2(w.z() - t.z(), t.x() - w.x());
  e.roll = std::atan2(t.z() - i.z(), t.y() - i.y());
  return e;
}

std::optional<Quat> palm_orientation(const Landmarks3D& p) {
  return palm_orientation(p[wrist], p[index_mcp], p[pinky_mcp]);
}

std::optional<Quat> palm_orientation(const Vec3& w, const Vec3& index, const Vec3& pinky) {
  const Vec3 forward = 0.5 * (index + pinky) - w;
  const Vec3 lateral = index - pinky;
  const Vec3 normal = forward.cross(lateral);
  if (forward.norm() < 1e-9 || lateral.norm() < 1e-9 ||
      normal.norm() < 1e-6 * forward.norm() * lateral.norm())
    return std::nullopt;
  Mat3 r;
  r.col(0) = forward.normalized();
  r.col(2) = normal.normalized();
  r.col(1) = r.col(2).cross(r.col(0));
  return Quat(r).normalized();
}

double thumb_index_distance(const Landmarks3D& p) { return (p[thumb_tip] - p[index_tip]).norm(); }

namespace {

// How far from the wrist a chain of bones (metacarpal, three phalanges) reaches with each finger
// joint flexed by phi: in the finger's plane, the k-th phalanx turned k phi from the metacarpal.
double reach(const std::array<double, 4>& bone, double phi) {
  double x = bone[0], y = 0;
  for (int k = 1; k < 4; ++k) x += bone[k] * std::cos(k * phi), y += bone[k] * std::sin(k * phi);
  return std::hypot(x, y);
}

}  // namespace

double hand_opening(const Landmarks3D& p) {
  constexpr double kRightAngle = std::numbers::pi / 2;
  double flexion = 0;
  for (int f = 0; f < 4; ++f) {
    const int mcp = index_mcp + 4 * f;
    const std::array<int, 5> chain = {wrist, mcp, mcp + 1, mcp + 2, mcp + 3};
    std::array<double, 4> bone;
    for (int k = 0; k < 4; ++k) bone[k] = (p[chain[k + 1]] - p[chain[k]]).norm();
    const double target = (p[chain[4]] - p[wrist]).norm();
    // reach() falls monotonically over [0, 90 deg]: bisection (45 halvings: below 1e-13 rad).
    double lo = 0, hi = kRightAngle;
    if (target >= reach(bone, lo)) hi = lo;
    else if (target <= reach(bone, hi)) lo = hi;
    for (int it = 0; it < 45 && hi - lo > 0; ++it) {
      const double mid = 0.5 * (lo + hi);
      (reach(bone, mid) > target ? lo : hi) = mid;
    }
    flexion += 0.5 * (lo + hi);
  }
  return 1 - flexion / 4 / kRightAngle;
}

bool GraspDetector::update(double d) {
  if (closed_) {
    if (d > open_above_) closed_ = false;
  } else if (d < close_below_) {
    closed_ = true;
  }
  return closed_;
}

HandSample hand_sample(double t, const Landmarks3D& p, OrientationFeature feature) {
  HandSample s;
  s.t = t;
  s.wrist = p[wrist];
  s.thumb_index = thumb_index_distance(p);
  if (feature == OrientationFeature::paper) {
    s.euler = paper_orientation(p);
    s.hand = quat_from_euler(s.euler);
    s.valid = true;
  } else if (auto q = palm_orientation(p)) {
    s.hand = *q;
    s.euler = euler_from_quat(*q);
    s.valid = true;
  }
  return s;
}

}  // namespace mimic
