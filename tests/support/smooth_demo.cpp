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

}  // namespace mimic::fixtures
