#include "learn/synth/varied_task.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mimic::synth {
namespace {

double min_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

// The task: from above the table's left side down to an object, over to the right and down to place.
const Vec3 kFrom(0.35, -0.25, 0.30), kTo(0.55, 0.25, 0.12);

Vec3 task_path(double u, bool corrupted) {
  const Vec3 from = kFrom, to = kTo;
  const double m = min_jerk(u);
  Vec3 p = from + (to - from) * m;
  const double arc = std::sin(std::numbers::pi * u);
  p.z() += (corrupted ? 0.25 : 0.10) * arc;
  p.x() += (corrupted ? -0.15 : 0.05) * arc;
  return p;
}

}  // namespace

Vec3 VariedTask::position(std::size_t i, double u) const {
  const TaskVariation& v = variations[i];
  const double bump = std::exp(-std::pow((u - 0.5) / 0.12, 2));
  const Vec3 sideways = Vec3::UnitZ().cross(kTo - kFrom).normalized();
  return task_path(u, v.corrupted) + (1 - min_jerk(u)) * v.start_offset + v.deviation * bump * sideways;
}

Quat VariedTask::orientation(std::size_t, double u) const {
  // Pointing down, turning 40 deg about the vertical and tilting 15 deg on the way.
  const double m = min_jerk(u);
  return Quat(Eigen::AngleAxisd(0.7 * m, Vec3::UnitZ()) *
              Eigen::AngleAxisd(0.26 * std::sin(std::numbers::pi * u), Vec3::UnitY()) *
              Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()));
}

double VariedTask::time_at(std::size_t i, double u) const {
  const TaskVariation& v = variations[i];
  return v.duration * (u + v.pace * std::sin(2 * std::numbers::pi * u) / (2 * std::numbers::pi));
}

Demonstration VariedTask::demonstration(std::size_t i) const {
  const double duration = variations[i].duration;
  const auto n = static_cast<std::size_t>(std::floor(duration * fps)) + 1;
  Demonstration d;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = std::min(static_cast<double>(k) / fps, duration);
    // The phase at t: time_at is increasing, so bisection.
    double lo = 0, hi = 1;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (time_at(i, mid) < t ? lo : hi) = mid;
    }
    const double u = 0.5 * (lo + hi);
    d.t.push_back(t);
    d.position.push_back(position(i, u));
    d.orientation.push_back(orientation(i, u));
    d.grip.push_back(u >= close_u && u < release_u ? 1.0 : 0.0);
  }
  return d;
}

std::vector<Demonstration> VariedTask::demonstrations() const {
  std::vector<Demonstration> out;
  for (std::size_t i = 0; i < variations.size(); ++i) out.push_back(demonstration(i));
  return out;
}

VariedTask five_demo_task(bool with_corrupted) {
  VariedTask task;
  task.variations = {
      {Vec3(0.02, 0.00, 0.00), 3.6, 0.3, -0.02, false},
      {Vec3(-0.01, 0.01, 0.00), 4.2, -0.2, 0.01, false},
      {Vec3(0.00, -0.02, 0.01), 4.0, 0.0, 0.00, false},
      {Vec3(0.01, 0.01, -0.01), 4.4, 0.1, -0.01, false},
      {Vec3(-0.02, 0.00, 0.00), 3.8, -0.3, 0.02, false},
  };
  if (with_corrupted) task.variations.push_back({Vec3::Zero(), 4.0, 0.0, 0.0, true});
  return task;
}

}  // namespace mimic::synth
