#include "learn/promp/time_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/dmp/fit.hpp"
#include "learn/promp/dtw.hpp"

namespace mimic {
namespace {

// Linear interpolation in a strictly increasing table xs -> ys, clamped to its ends.
double interpolate(std::span<const double> xs, std::span<const double> ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const auto k = static_cast<std::size_t>(it - xs.begin()) - 1;
  const double f = (x - xs[k]) / (xs[k + 1] - xs[k]);
  return (1 - f) * ys[k] + f * ys[k + 1];
}

std::vector<double> relative_times(const Demonstration& d) {
  std::vector<double> t(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) t[i] = d.t[i] - d.t.front();
  return t;
}

// The demo's time at each reference sample: the mean of the paired samples' times, smoothed by a
// moving average of `half` samples each side (narrowed at the ends, which stay pinned), then made
// strictly increasing.
std::vector<double> warp_from_path(const WarpPath& path, std::size_t n_reference, std::span<const double> other_t,
                                   std::size_t half) {
  std::vector<double> sum(n_reference, 0), count(n_reference, 0);
  for (const auto& [i, j] : path.pairs) {
    sum[i] += other_t[j];
    count[i] += 1;
  }
  std::vector<double> raw(n_reference);
  for (std::size_t i = 0; i < n_reference; ++i) raw[i] = sum[i] / count[i];
  raw.front() = 0;
  raw.back() = other_t.back();
  std::vector<double> warp(n_reference);
  for (std::size_t i = 0; i < n_reference; ++i) {
    const std::size_t h = std::min({half, i, n_reference - 1 - i});
    double s = 0;
    for (std::size_t k = i - h; k <= i + h; ++k) s += raw[k];
    warp[i] = s / static_cast<double>(2 * h + 1);
  }
  // Strictly increasing: a stall of the warp would make the resampled demo stand still, and its
  // clock would not increase. The smallest step is a thousandth of the mean one.
  const double floor_step = 1e-3 * other_t.back() / static_cast<double>(n_reference - 1);
  for (std::size_t i = 1; i < n_reference; ++i) warp[i] = std::max(warp[i], warp[i - 1] + floor_step);
  // Back onto [0, duration] if the floor pushed the end past it (by at most n floor steps).
  const double end = warp.back();
  if (end > other_t.back())
    for (double& w : warp) w *= other_t.back() / end;
  return warp;
}

}  // namespace

Demonstration resample(const Demonstration& demo, std::span<const double> at, std::span<const double> clock) {
  const std::vector<double> t = relative_times(demo);
  std::vector<Quat> q = demo.orientation;
  make_hemisphere_continuous(q);
  Demonstration out;
  out.t.assign(clock.begin(), clock.end());
  out.position.reserve(at.size());
  out.orientation.reserve(at.size());
  out.grip.reserve(at.size());
  for (const double x : at) {
    std::size_t k = 0;
    double f = 0;
    if (x >= t.back()) k = t.size() - 2, f = 1;
    else if (x > 0) {
      k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
      f = (x - t[k]) / (t[k + 1] - t[k]);
    }
    out.position.push_back((1 - f) * demo.position[k] + f * demo.position[k + 1]);
    out.orientation.push_back(slerp(q[k], q[k + 1], f));
    out.grip.push_back((1 - f) * demo.grip[k] + f * demo.grip[k + 1]);
  }
  return out;
}

Warp warp_onto(const Demonstration& ref, const Demonstration& other, const AlignmentOptions& options) {
  const std::vector<double> ref_t = relative_times(ref);
  const std::size_t n = ref.size();
  const double ref_step = ref_t.back() / static_cast<double>(n - 1);
  const auto half = static_cast<std::size_t>(std::lround(options.warp_smoothing / ref_step));
  const double rho = options.metres_per_radian, gamma = options.metres_per_grip;
  const WarpPath path = dynamic_time_warp(n, other.size(), [&](std::size_t i, std::size_t j) {
    const double dp = (ref.position[i] - other.position[j]).squaredNorm();
    const double dq = rho * angular_distance(ref.orientation[i], other.orientation[j]);
    const double dg = gamma * (ref.grip[i] - other.grip[j]);
    return std::sqrt(dp + dq * dq + dg * dg);
  });
  return {warp_from_path(path, n, relative_times(other), half), path.cost / static_cast<double>(path.pairs.size())};
}

AlignedDemos align_demonstrations(std::span<const Demonstration> demos, const AlignmentOptions& options) {
  if (demos.size() < 2)
    throw InputError("demos", "a distribution needs at least 2 demonstrations; got " + std::to_string(demos.size()));
  for (std::size_t i = 0; i < demos.size(); ++i) {
    try {
      validate_demonstration(demos[i]);
    } catch (const InputError& e) {
      throw InputError("demos", "demonstration " + std::to_string(i) + ": " + e.what());
    }
  }
  // The reference: the demonstration of median duration (the lower median for an even count).
  std::vector<std::size_t> order(demos.size());
  std::iota(order.begin(), order.end(), 0);
  auto duration = [&](std::size_t i) { return demos[i].t.back() - demos[i].t.front(); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return duration(a) < duration(b); });
  AlignedDemos out;
  out.reference = order[(demos.size() - 1) / 2];
  const Demonstration& ref = demos[out.reference];
  const std::size_t n = ref.size();

  out.source_time.resize(demos.size());
  out.cost.assign(demos.size(), 0);
  for (std::size_t d = 0; d < demos.size(); ++d) {
    if (d == out.reference) {
      out.source_time[d] = relative_times(ref);
      continue;
    }
    Warp w = warp_onto(ref, demos[d], options);
    out.cost[d] = w.cost;
    out.source_time[d] = std::move(w.source_time);
  }
  out.t.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0;
    for (const auto& w : out.source_time) s += w[k];
    out.t[k] = s / static_cast<double>(demos.size());
  }
  out.demos.reserve(demos.size());
  for (std::size_t d = 0; d < demos.size(); ++d) out.demos.push_back(resample(demos[d], out.source_time[d], out.t));
  return out;
}

double common_time(const AlignedDemos& aligned, std::size_t index, double source_t) {
  return interpolate(aligned.source_time[index], aligned.t, source_t);
}

}  // namespace mimic
