#include "learn/features/track/mean_filter.hpp"

#include <algorithm>
#include <cassert>
#include <vector>

#include "core/error.hpp"

namespace mimic {

void mean_filter(std::span<const double> in, std::span<double> out, int k) {
  assert(in.size() == out.size() && k >= 1);
  const auto n = static_cast<std::ptrdiff_t>(in.size());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double sum = 0;
    mean_filter_window(i, n, k, [&](std::ptrdiff_t j, double w) { sum += w * in[j]; });
    out[i] = sum;
  }
}

void mean_filter_quaternions(std::span<const Quat> in, std::span<Quat> out, int k) {
  assert(in.size() == out.size() && k >= 1);
  const auto n = static_cast<std::ptrdiff_t>(in.size());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    // The weighted mean rotation (Karcher): the rotation m at which the window's rotations,
    // each seen from m, average to none. Started at the sample, a few steps converge.
    Quat m = in[static_cast<std::size_t>(i)];
    for (int step = 0; step < kKarcherSteps; ++step) {
      Vec3 r = Vec3::Zero();
      mean_filter_window(i, n, k, [&](std::ptrdiff_t j, double w) {
        r += w * quat_log(m.conjugate() * in[static_cast<std::size_t>(j)]);
      });
      m = (m * quat_exp(r)).normalized();
      if (r.squaredNorm() < 1e-24) break;
    }
    out[static_cast<std::size_t>(i)] = m;
  }
}

HandTrack smooth_track(const HandTrack& track, int k) {
  const std::size_t n = track.samples.size();
  for (const HandSample& s : track.samples)
    if (!s.valid && !s.interpolated)
      throw InputError("track", "fill gaps before filtering (sample at t=" + std::to_string(s.t) +
                                    " s has no hand)");
  HandTrack out = track;
  out.filter_window = k;
  if (k <= 1 || n < 2) return out;
  // Channels: wrist x y z, yaw, pitch, roll, thumb-index distance.
  std::vector<double> in(n), filtered(n);
  auto run = [&](auto get, auto set) {
    for (std::size_t i = 0; i < n; ++i) in[i] = get(track.samples[i]);
    mean_filter(in, filtered, k);
    for (std::size_t i = 0; i < n; ++i) set(out.samples[i], filtered[i]);
  };
  for (int a = 0; a < 3; ++a)
    run([a](const HandSample& s) { return s.wrist[a]; },
        [a](HandSample& s, double v) { s.wrist[a] = v; });
  run([](const HandSample& s) { return s.thumb_index; },
      [](HandSample& s, double v) { s.thumb_index = v; });
  if (std::all_of(track.samples.begin(), track.samples.end(), [](const HandSample& s) { return s.hand_opening.has_value(); }))
    run([](const HandSample& s) { return *s.hand_opening; }, [](HandSample& s, double v) { s.hand_opening = v; });
  const bool all_landmarks = std::all_of(track.samples.begin(), track.samples.end(),
                                         [](const HandSample& s) { return s.landmarks.has_value(); });
  if (all_landmarks)
    for (std::size_t j = 0; j < 21; ++j)
      for (int a = 0; a < 3; ++a)
        run([j, a](const HandSample& s) { return (*s.landmarks)[j][a]; },
            [j, a](HandSample& s, double v) { (*s.landmarks)[j][a] = v; });
  if (track.orientation_feature == OrientationFeature::paper) {
    auto filter_angle = [&](double EulerYpr::*angle) {
      for (std::size_t i = 0; i < n; ++i) in[i] = track.samples[i].euler.*angle;
      unwrap_angles(in);
      mean_filter(in, filtered, k);
      for (std::size_t i = 0; i < n; ++i) out.samples[i].euler.*angle = filtered[i];
    };
    filter_angle(&EulerYpr::yaw);
    filter_angle(&EulerYpr::pitch);
    filter_angle(&EulerYpr::roll);
    for (HandSample& s : out.samples) s.hand = quat_from_euler(s.euler);
  } else {
    std::vector<Quat> q(n), qf(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = track.samples[i].hand;
    mean_filter_quaternions(q, qf, k);
    for (std::size_t i = 0; i < n; ++i) {
      out.samples[i].hand = qf[i];
      out.samples[i].euler = euler_from_quat(qf[i]);
    }
    std::vector<double> angles(n);
    for (double EulerYpr::*a : {&EulerYpr::yaw, &EulerYpr::pitch, &EulerYpr::roll}) {
      for (std::size_t i = 0; i < n; ++i) angles[i] = out.samples[i].euler.*a;
      unwrap_angles(angles);
      for (std::size_t i = 0; i < n; ++i) out.samples[i].euler.*a = angles[i];
    }
  }
  return out;
}

}  // namespace mimic
