#include "robot/ease.hpp"

#include <algorithm>
#include <cmath>

namespace mimic::robot {
namespace {

// The movement at its own time s (from the first sample), between its samples.
TrajectorySample at(const std::vector<TrajectorySample>& m, double dt, double s) {
  const double x = s / dt;
  const auto j = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(x))), m.size() - 2);
  const double u = std::clamp(x - static_cast<double>(j), 0.0, 1.0);
  const TrajectorySample& a = m[j];
  const TrajectorySample& b = m[j + 1];
  // Quintic Hermite on (p, v, a) at both ends, in u with h = dt.
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u, h = dt;
  const double h0 = 1 - 10 * u3 + 15 * u4 - 6 * u5, h1 = u - 6 * u3 + 8 * u4 - 3 * u5,
               h2 = 0.5 * (u2 - 3 * u3 + 3 * u4 - u5), h3 = 10 * u3 - 15 * u4 + 6 * u5,
               h4 = -4 * u3 + 7 * u4 - 3 * u5, h5 = 0.5 * (u3 - 2 * u4 + u5);
  const double d0 = -30 * u2 + 60 * u3 - 30 * u4, d1 = 1 - 18 * u2 + 32 * u3 - 15 * u4,
               d2 = 0.5 * (2 * u - 9 * u2 + 12 * u3 - 5 * u4), d3 = -d0, d4 = -12 * u2 + 28 * u3 - 15 * u4,
               d5 = 0.5 * (3 * u2 - 8 * u3 + 5 * u4);
  const double e0 = -60 * u + 180 * u2 - 120 * u3, e1 = -36 * u + 96 * u2 - 60 * u3,
               e2 = 0.5 * (2 - 18 * u + 36 * u2 - 20 * u3), e3 = -e0, e4 = -24 * u + 84 * u2 - 60 * u3,
               e5 = 0.5 * (6 * u - 24 * u2 + 20 * u3);
  TrajectorySample out;
  out.position = h0 * a.position + h1 * h * a.velocity + h2 * h * h * a.acceleration + h3 * b.position +
                 h4 * h * b.velocity + h5 * h * h * b.acceleration;
  out.velocity = (d0 * a.position + d1 * h * a.velocity + d2 * h * h * a.acceleration + d3 * b.position +
                  d4 * h * b.velocity + d5 * h * h * b.acceleration) / h;
  out.acceleration = (e0 * a.position + e1 * h * a.velocity + e2 * h * h * a.acceleration + e3 * b.position +
                      e4 * h * b.velocity + e5 * h * h * b.acceleration) / (h * h);
  out.orientation = a.orientation.slerp(u, b.orientation).normalized();
  out.angular_velocity = (1 - u) * a.angular_velocity + u * b.angular_velocity;
  out.gripper = u < 1 ? a.gripper : b.gripper;
  return out;
}

// One eased sample: the movement at s, its rates times s' (and s'').
TrajectorySample warped(const std::vector<TrajectorySample>& m, double dt, double s, double ds, double dds) {
  TrajectorySample x = at(m, dt, s);
  x.acceleration = ds * ds * x.acceleration + dds * x.velocity;
  x.velocity *= ds;
  x.angular_velocity *= ds;  // (angular acceleration is not a column: read off the samples)
  return x;
}

}  // namespace

Eased ease_ends(Trajectory& trajectory, const Ease& ease) {
  auto& m = trajectory.samples;
  if (m.size() < 4 || ease.time <= 0 || (!ease.in && !ease.out)) return {};
  const double dt = m[1].t - m[0].t, t0 = m.front().t;
  const std::size_t steps = m.size() - 1;
  // Each eased stretch: 2k served steps over k steps of the movement.
  const auto half_steps = [&](bool on) -> std::size_t {
    if (!on) return 0;
    const auto k = static_cast<std::size_t>(std::ceil(ease.time / (2 * dt) - 1e-9));
    return std::clamp<std::size_t>(k, 1, std::max<std::size_t>(1, steps / 10));
  };
  const std::size_t kin = half_steps(ease.in), kout = half_steps(ease.out);
  if (kin + kout >= steps) return {};
  std::vector<TrajectorySample> out;
  out.reserve(m.size() + kin + kout);
  const double t_in = 2.0 * static_cast<double>(kin) * dt, t_out = 2.0 * static_cast<double>(kout) * dt;
  for (std::size_t k = 0; k < 2 * kin; ++k) {  // s' = 3 r^2 - 2 r^3 from 0
    const double r = static_cast<double>(k) / static_cast<double>(2 * kin), r2 = r * r, r3 = r2 * r;
    out.push_back(warped(m, dt, t_in * (r3 - 0.5 * r2 * r2), 3 * r2 - 2 * r3, 6 * (r - r2) / t_in));
  }
  for (std::size_t j = kin; j + kout <= steps; ++j) out.push_back(m[j]);
  const double s_out = static_cast<double>(steps - kout) * dt;
  for (std::size_t k = 1; k <= 2 * kout; ++k) {  // s' = 1 - (3 r^2 - 2 r^3) to 0
    const double r = static_cast<double>(k) / static_cast<double>(2 * kout), r2 = r * r, r3 = r2 * r;
    out.push_back(warped(m, dt, s_out + t_out * (r - r3 + 0.5 * r2 * r2), 1 - 3 * r2 + 2 * r3, -6 * (r - r2) / t_out));
  }
  if (kout > 0) {  // exactly where the movement ends, and at rest
    out.back().position = m.back().position;
    out.back().orientation = m.back().orientation;
    out.back().velocity.setZero();
    out.back().acceleration.setZero();
    out.back().angular_velocity.setZero();
  }
  for (std::size_t k = 0; k < out.size(); ++k) out[k].t = t0 + static_cast<double>(k) * dt;
  m = std::move(out);
  return {static_cast<double>(kin) * dt, static_cast<double>(kout) * dt};
}

}  // namespace mimic::robot
