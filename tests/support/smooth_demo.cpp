#include "tests/support/smooth_demo.hpp"

#include <cmath>
#include <numbers>

namespace mimic::fixtures {

DemoPose smooth_demo_at(double t, double duration) {
  const double s = t / duration;
  const double mj = s * s * s * (10 - 15 * s + 6 * s * s);
  const double bump = std::pow(std::sin(std::numbers::pi * s), 2);
  const double deg = std::numbers::pi / 180;
  DemoPose p;
  p.position = Vec3(0.35 + 0.25 * mj + 0.05 * bump, -0.30 + 0.45 * mj, 0.20 + 0.10 * mj + 0.15 * bump * bump);
  p.orientation = quat_from_euler({40 * deg * (1 - mj), 50 * deg * mj, 10 * deg * bump});
  p.grip = (s > 0.2 && s < 0.8) ? 1.0 : 0.0;
  return p;
}

Demonstration smooth_demo(double duration, double rate) {
  Demonstration d;
  const int n = static_cast<int>(std::lround(duration * rate)) + 1;
  for (int i = 0; i < n; ++i) {
    const double t = duration * i / (n - 1);
    const DemoPose p = smooth_demo_at(t, duration);
    d.t.push_back(t);
    d.position.push_back(p.position);
    d.orientation.push_back(p.orientation);
    d.grip.push_back(p.grip);
  }
  return d;
}

Demonstration hand_turn_demo(double pitch_from_deg, double pitch_to_deg, double pitch_bump_deg) {
  Demonstration d = smooth_demo();
  const double deg = std::numbers::pi / 180;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double s = d.t[i] / d.t.back();
    const double mj = s * s * s * (10 - 15 * s + 6 * s * s), bump = std::pow(std::sin(std::numbers::pi * s), 2);
    const double pitch = pitch_from_deg + (pitch_to_deg - pitch_from_deg) * mj + pitch_bump_deg * bump;
    d.orientation[i] = gripper_from_hand(quat_from_euler({(40 - 50 * mj) * deg, pitch * deg, 15 * deg * bump}));
  }
  return d;
}

Demonstration hand_tip_over_demo(double miss_deg) {
  Demonstration d = smooth_demo();
  const double deg = std::numbers::pi / 180;
  const Quat start = quat_from_euler({std::numbers::pi, 45 * deg, 0});
  const Vec3 axis = Vec3(0, std::cos(miss_deg * deg), std::sin(miss_deg * deg));
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double s = d.t[i] / d.t.back(), mj = s * s * s * (10 - 15 * s + 6 * s * s);
    d.orientation[i] = gripper_from_hand(Quat(Eigen::AngleAxisd(-90 * deg * mj, axis)) * start);
  }
  return d;
}

}  // namespace mimic::fixtures
