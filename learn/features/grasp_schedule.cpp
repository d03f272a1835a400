#include "learn/features/grasp_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "learn/features/hand/hand_features.hpp"

namespace mimic {
namespace {

struct Split {
  double low_mean = 0, high_mean = 0;
  bool two_classes = false;
};

// Otsu's split of the values into a low (closed) and a high (open) class: maximum between-class
// variance.
Split otsu(std::vector<double> v) {
  Split out;
  if (v.empty()) return out;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  double total = 0;
  for (double x : v) total += x;
  double best = -1, low_sum = 0;
  for (std::size_t k = 1; k < n; ++k) {  // classes v[0, k) and v[k, n)
    low_sum += v[k - 1];
    if (v[k] == v[k - 1]) continue;
    const double w0 = static_cast<double>(k), w1 = static_cast<double>(n - k);
    const double m0 = low_sum / w0, m1 = (total - low_sum) / w1;
    const double between = w0 * w1 * (m1 - m0) * (m1 - m0);
    if (between > best) best = between, out.low_mean = m0, out.high_mean = m1, out.two_classes = true;
  }
  return out;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

const GraspLevels& grasp_levels(GraspMeasure measure) {
  return measure == GraspMeasure::closure ? kOpeningLevels : kDistanceLevels;
}

void drop_short_runs(std::span<const double> t, std::vector<bool>& closed, double dwell) {
  const std::size_t n = closed.size();
  if (n < 3 || dwell <= 0) return;
  for (;;) {
    // Interior runs [begin, end) with a run of the other state on each side.
    std::size_t best_begin = 0, best_end = 0;
    double best_length = dwell;
    std::size_t begin = 0;
    while (begin < n) {
      std::size_t end = begin + 1;
      while (end < n && closed[end] == closed[begin]) ++end;
      if (begin > 0 && end < n) {
        const double length = t[end] - t[begin];  // how long the state held
        // Held exactly `dwell` (3 frames at 10 Hz, however their stamps round) is kept.
        if (length < best_length - 1e-6) best_length = length, best_begin = begin, best_end = end;
      }
      begin = end;
    }
    if (best_end == 0) return;
    for (std::size_t i = best_begin; i < best_end; ++i) closed[i] = !closed[i];
  }
}

GraspSchedule grasp_schedule(std::span<const double> t, std::span<const double> distance,
                             std::span<const bool> observed, const GraspOptions& o) {
  GraspSchedule out;
  const std::size_t n = distance.size();
  if (o.threshold) {
    out.close_below = *o.threshold;
    out.open_above = o.release.value_or(*o.threshold);
  } else {
    out.automatic = true;
    std::vector<double> seen;
    for (std::size_t i = 0; i < n; ++i)
      if (observed[i] && std::isfinite(distance[i])) seen.push_back(distance[i]);
    const Split s = otsu(seen);
    const GraspLevels& l = o.levels;
    if (s.two_classes && s.high_mean - s.low_mean >= l.min_separation) {
      // The grasp closes once the hand has closed close_fraction of the way from its open level
      // toward its closed level and reopens only a fifth of the gap between the levels above that
      // (at most max_hysteresis): the form of the fixed thresholds (grasp_threshold,
      // grasp_release_threshold above it).
      const double gap = s.high_mean - s.low_mean;
      const double split = std::clamp(s.high_mean - l.close_fraction * gap, l.threshold_min, l.threshold_max);
      out.close_below = split;
      out.open_above = split + std::min(0.2 * gap, l.max_hysteresis);
    } else {
      // One grip throughout: closed or open as a whole.
      const bool closed = !seen.empty() && median(seen) < l.constant_split;
      out.close_below = out.open_above = l.constant_split;
      out.closed.assign(n, closed);
      return out;
    }
  }
  GraspDetector detector(out.close_below, out.open_above);
  out.closed.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.closed.push_back(detector.update(distance[i]));
  drop_short_runs(t, out.closed, o.dwell);
  return out;
}

void close_where_the_grip_is_made(std::span<const double> t, std::span<const double> measure,
                                  std::span<const Vec3> wrist, std::vector<bool>& closed) {
  const std::size_t n = closed.size();
  if (n < 3 || t.size() != n || measure.size() != n || wrist.size() != n) return;
  constexpr double kApproachWindow = 0.3;  // s: the hand's way toward the object before the crossing
  const auto minimum_at = [](double before, double here, double after) {
    return std::isfinite(before) && std::isfinite(here) && std::isfinite(after) && here <= before && here <= after;
  };
  for (std::size_t c = 1; c < n; ++c) {
    if (!closed[c] || closed[c - 1]) continue;
    std::size_t end = c;  // the closed run [c, end)
    while (end < n && closed[end]) ++end;
    std::size_t from = c;
    while (from > 0 && t[c] - t[from] < kApproachWindow) --from;
    const Vec3 way = wrist[c] - wrist[from];
    const Vec3 toward = way.norm() > 0 ? Vec3(way.normalized()) : Vec3::Zero();
    // The wrist's velocity toward the object, by central differences (one-sided at the ends).
    const auto approach = [&](std::size_t k) {
      const std::size_t a = k > 0 ? k - 1 : k, b = std::min(k + 1, n - 1);
      return t[b] > t[a] ? toward.dot(wrist[b] - wrist[a]) / (t[b] - t[a]) : 0.0;
    };
    std::size_t made = c;
    for (; made < end; ++made) {
      if (made + 1 >= n) break;  // the recording ends closing: keep the crossing
      const bool fingers_stopped = minimum_at(measure[made - 1], measure[made], measure[made + 1]);
      const double v = approach(made);
      const bool hand_stopped = toward.isZero() || v <= 0 || (v <= approach(made - 1) && v <= approach(made + 1));
      if (fingers_stopped || hand_stopped) break;
    }
    if (made >= end) made = c;  // the hand never settles while closed: the crossing, as before
    for (std::size_t k = c; k < made; ++k) closed[k] = false;
    c = end;
  }
}

GraspSchedule apply_grasp_schedule(HandTrack& track, const GraspOptions& options) {
  const std::size_t n = track.samples.size();
  std::vector<double> t(n), d(n);
  std::vector<Vec3> wrist(n);
  std::unique_ptr<bool[]> observed(new bool[n]);
  for (std::size_t i = 0; i < n; ++i) {
    const HandSample& s = track.samples[i];
    t[i] = s.t, d[i] = s.grasp_signal(track.grasp_measure), observed[i] = s.valid;
    // A gap not filled in has no wrist: no approach is read across it.
    wrist[i] = s.valid || s.interpolated ? s.wrist : Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  GraspOptions o = options;
  o.levels = grasp_levels(track.grasp_measure);  // the track's measure decides the unit
  GraspSchedule g = grasp_schedule(t, d, std::span<const bool>(observed.get(), n), o);
  // The automatic threshold finds the closing; its end is where the gripper closes. A fixed
  // threshold is the user's rule (the paper's), followed as it is.
  if (g.automatic) close_where_the_grip_is_made(t, d, wrist, g.closed);
  for (std::size_t i = 0; i < n; ++i) track.samples[i].grasp = g.closed[i];
  track.grasp_threshold = g.close_below;
  track.grasp_release_threshold = g.open_above;
  track.grasp_threshold_auto = g.automatic;
  return g;
}

}  // namespace mimic
