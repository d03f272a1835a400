#include "learn/features/track/gap_filling.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "core/error.hpp"

namespace mimic {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}

constexpr double kTurn = 2 * std::numbers::pi;

// The orientation is one fact, the hand (core/hand_track.hpp). A paper track's hand comes from its
// angles (the paper's feature, eq. 6), so the angles are interpolated and the hand read from them;
// a palm track's hand is interpolated on the sphere and the angles read from it, each taking the
// whole turn nearest the interpolated angle so the track stays unwrapped.
void interpolate_orientation(const HandSample& a, const HandSample& b, HandSample& s, OrientationFeature feature) {
  const double w = (s.t - a.t) / (b.t - a.t);
  auto lerp_angle = [w](double x, double y) {
    double d = y - x;
    d -= kTurn * std::round(d / kTurn);
    return x + w * d;
  };
  const EulerYpr lerped{lerp_angle(a.euler.yaw, b.euler.yaw), lerp_angle(a.euler.pitch, b.euler.pitch),
                        lerp_angle(a.euler.roll, b.euler.roll)};
  if (feature == OrientationFeature::paper) {
    s.euler = lerped;
    s.hand = quat_from_euler(lerped);
  } else {
    s.hand = slerp(a.hand, b.hand, w);
    s.euler = euler_near(s.hand, lerped);
  }
}

void interpolate(const HandSample& a, const HandSample& b, HandSample& s, OrientationFeature feature) {
  const double w = (s.t - a.t) / (b.t - a.t);
  s.wrist = (1 - w) * a.wrist + w * b.wrist;
  interpolate_orientation(a, b, s, feature);
  s.thumb_index = (1 - w) * a.thumb_index + w * b.thumb_index;
  if (a.hand_opening && b.hand_opening) s.hand_opening = (1 - w) * *a.hand_opening + w * *b.hand_opening;
  if (a.landmarks && b.landmarks) {
    s.landmarks.emplace();
    for (std::size_t i = 0; i < s.landmarks->size(); ++i) (*s.landmarks)[i] = (1 - w) * (*a.landmarks)[i] + w * (*b.landmarks)[i];
  }
  s.hand_scale = (1 - w) * a.hand_scale + w * b.hand_scale;
  s.grasp = a.grasp;
  s.interpolated = true;
}

// Orientation gaps: observed frames whose hand turned too fast take the orientation of the kept
// ones around them (before the position gaps are filled from their neighbours); at either end of
// the track, the nearest kept one's.
void fill_orientation_gaps(HandTrack& track) {
  auto& v = track.samples;
  auto kept = [&](std::size_t i) { return v[i].valid && !v[i].orientation_interpolated; };
  std::optional<std::size_t> prev;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].valid) continue;
    if (kept(i)) {
      prev = i;
      continue;
    }
    std::optional<std::size_t> next;
    for (std::size_t j = i + 1; j < v.size() && !next; ++j)
      if (kept(j)) next = j;
    if (prev && next) interpolate_orientation(v[*prev], v[*next], v[i], track.orientation_feature);
    else if (prev || next) v[i].hand = v[prev ? *prev : *next].hand, v[i].euler = v[prev ? *prev : *next].euler;
  }
}

}  // namespace

GapReport fill_gaps(HandTrack& track, double max_gap) {
  auto& v = track.samples;
  GapReport report;
  std::size_t first = 0;
  while (first < v.size() && !v[first].valid) ++first;
  std::size_t last = v.size();
  while (last > first && !v[last - 1].valid) --last;
  if (last - first < 2)
    throw InputError("track", "the hand is seen in fewer than 2 frames; nothing to learn from");
  report.samples_trimmed = first + (v.size() - last);
  v.erase(v.begin() + static_cast<long>(last), v.end());
  v.erase(v.begin(), v.begin() + static_cast<long>(first));
  fill_orientation_gaps(track);

  std::size_t prev = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!v[i].valid) continue;
    const double gap = v[i].t - v[prev].t;
    if (i - prev > 1) {
      report.longest_gap = std::max(report.longest_gap, gap);
      if (gap > max_gap + 1e-9)
        throw InputError("track", "the hand is lost for " + seconds(gap) + " after t=" +
                                      seconds(v[prev].t) + ", longer than max_gap " +
                                      seconds(max_gap));
      for (std::size_t j = prev + 1; j < i; ++j) interpolate(v[prev], v[i], v[j], track.orientation_feature);
      ++report.gaps_filled;
      report.samples_filled += i - prev - 1;
    }
    prev = i;
  }
  return report;
}

}  // namespace mimic
