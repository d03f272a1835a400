// The orientation gate: a frame whose hand would turn faster than a hand can keeps its position
// and has its orientation filled in from the frames around it (track_plausibility.hpp,
// gap_filling.hpp).
#include <gtest/gtest.h>

#include <numbers>

#include "learn/features/track/gap_filling.hpp"
#include "learn/features/track/track_plausibility.hpp"

using namespace mimic;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// n palm samples at 10 Hz, the hand turning `deg_per_frame` about z, the wrist moving 1 cm a frame.
HandTrack turning(int n, double deg_per_frame) {
  HandTrack t;
  t.orientation_feature = OrientationFeature::palm;
  for (int i = 0; i < n; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = true;
    s.wrist = Vec3(0.4 + 0.01 * i, 0, 0.2);
    s.hand = quat_z(deg_per_frame * i * kDeg);
    s.euler = euler_from_quat(s.hand);
    t.samples.push_back(s);
  }
  return t;
}

void flip(HandSample& s, double deg) {
  s.hand = s.hand * quat_x(deg * kDeg);
  s.euler = euler_from_quat(s.hand);
}

}  // namespace

TEST(OrientationGate, AOneFrameFlipBecomesAnOrientationGapFilledBySlerp) {
  HandTrack t = turning(12, 2);
  flip(t.samples[6], 120);  // a mirrored palm: 120 degrees in a tenth of a second
  const Vec3 wrist = t.samples[6].wrist;
  const PlausibilityReport r = reject_implausible(t, {});
  EXPECT_EQ(r.turned_too_fast, 1u);
  EXPECT_EQ(r.too_fast, 0u);
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    EXPECT_TRUE(t.samples[i].valid) << i;  // the position was observed: kept
    EXPECT_EQ(t.samples[i].orientation_interpolated, i == 6) << i;
  }
  fill_gaps(t, 0.5);
  EXPECT_EQ(t.samples[6].wrist, wrist);
  EXPECT_LT(angular_distance(t.samples[6].hand, quat_z(12 * kDeg)), 1e-9);  // halfway from 10 to 14 degrees
  EXPECT_LT(angular_distance(quat_from_euler(t.samples[6].euler), t.samples[6].hand), 1e-9);
}

TEST(OrientationGate, AFastTurnAHandCanMakeIsKept) {
  HandTrack t = turning(20, 0.9 * 10 / kDeg / 10);  // 90 % of the default 10 rad/s, at 10 Hz
  EXPECT_EQ(reject_implausible(t, {}).turned_too_fast, 0u);
  for (const HandSample& s : t.samples) EXPECT_FALSE(s.orientation_interpolated);
}

TEST(OrientationGate, AWrongFirstFrameTakesTheOrientationOfTheFirstKeptOne) {
  HandTrack t = turning(8, 1);
  flip(t.samples[0], 90);
  EXPECT_EQ(reject_implausible(t, {}).turned_too_fast, 1u);
  EXPECT_TRUE(t.samples[0].orientation_interpolated);
  fill_gaps(t, 0.5);
  ASSERT_EQ(t.samples.size(), 8u);  // not trimmed: its position was observed
  EXPECT_LT(angular_distance(t.samples[0].hand, t.samples[1].hand), 1e-12);
}

TEST(OrientationGate, TheLimitIsAParameter) {
  HandTrack t = turning(12, 2);
  flip(t.samples[6], 40);  // 40 degrees in 0.1 s: 7 rad/s
  PlausibilityOptions o;
  o.max_angular_speed = 20;
  EXPECT_EQ(reject_implausible(t, o).turned_too_fast, 0u);
  o.max_angular_speed = 5;
  HandTrack u = turning(12, 2);
  flip(u.samples[6], 40);
  EXPECT_EQ(reject_implausible(u, o).turned_too_fast, 1u);
}

TEST(OrientationGate, APaperTrackFillsItsAngles) {
  HandTrack t = turning(5, 2);
  t.orientation_feature = OrientationFeature::paper;
  for (HandSample& s : t.samples) s.euler = {2.0 * s.t * 10 * kDeg, 0, 0}, s.hand = quat_from_euler(s.euler);
  t.samples[2].euler = {0, 0, 2.5};
  t.samples[2].hand = quat_from_euler(t.samples[2].euler);
  reject_implausible(t, {});
  ASSERT_TRUE(t.samples[2].orientation_interpolated);
  fill_gaps(t, 0.5);
  EXPECT_NEAR(t.samples[2].euler.yaw, 4 * kDeg, 1e-12);
  EXPECT_NEAR(t.samples[2].euler.roll, 0, 1e-12);
}
