#include "core/hand_track.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/error.hpp"

namespace mimic {
namespace {
constexpr std::array<GapReason, 5> kGapReasons = {GapReason::none, GapReason::no_hand, GapReason::no_depth,
                                                  GapReason::too_fast, GapReason::not_hand_shaped};
}

const char* to_string(GapReason r) {
  switch (r) {
    case GapReason::none: return "none";
    case GapReason::no_hand: return "no_hand";
    case GapReason::no_depth: return "no_depth";
    case GapReason::too_fast: return "too_fast";
    case GapReason::not_hand_shaped: return "not_hand_shaped";
  }
  return "none";
}

GapReason parse_gap_reason(const std::string& s, const std::string& field) {
  for (GapReason r : kGapReasons)
    if (s == to_string(r)) return r;
  throw InputError(field, "must be one of none, no_hand, no_depth, too_fast, not_hand_shaped, got '" + s + "'");
}

double HandSample::grasp_signal(GraspMeasure measure) const {
  if (measure == GraspMeasure::closure) return hand_opening.value_or(std::numeric_limits<double>::quiet_NaN());
  return thumb_index;
}

void unwrap_euler(HandTrack& track) {
  std::vector<HandSample*> seen;  // gaps carry no angles: they are stepped over, not unwrapped through
  for (HandSample& s : track.samples)
    if (s.valid || s.interpolated) seen.push_back(&s);
  std::vector<double> angles[3];
  for (const HandSample* s : seen)
    angles[0].push_back(s->euler.yaw), angles[1].push_back(s->euler.pitch), angles[2].push_back(s->euler.roll);
  for (auto& a : angles) unwrap_angles(a);
  for (std::size_t i = 0; i < seen.size(); ++i) seen[i]->euler = {angles[0][i], angles[1][i], angles[2][i]};
}

EulerYpr euler_near(const Quat& hand, const EulerYpr& near) {
  EulerYpr e = euler_from_quat(hand);
  constexpr double turn = 2 * std::numbers::pi;
  auto closest = [](double angle, double target) { return angle + turn * std::round((target - angle) / turn); };
  e.yaw = closest(e.yaw, near.yaw);
  e.pitch = closest(e.pitch, near.pitch);
  e.roll = closest(e.roll, near.roll);
  return e;
}

double frame_period(const HandTrack& track) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < track.samples.size(); ++i) steps.push_back(track.samples[i].t - track.samples[i - 1].t);
  if (steps.empty()) return 0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

}  // namespace mimic
