#include <gtest/gtest.h>

#include "core/error.hpp"
#include "learn/features/track/gap_filling.hpp"

using namespace mimic;

namespace {
HandTrack track_with(std::initializer_list<bool> valid) {
  HandTrack t;
  int i = 0;
  for (bool v : valid) {
    HandSample s;
    s.t = i * 0.1;
    s.valid = v;
    if (v) {
      s.wrist = Vec3(i, 2 * i, 0);
      s.hand = quat_z(0.2 * i);
      s.euler = euler_from_quat(s.hand);
      s.thumb_index = 0.01 * i;
      s.grasp = i < 3;
    }
    t.samples.push_back(s);
    ++i;
  }
  return t;
}
}  // namespace

TEST(GapFilling, InterpolatesShortGaps) {
  HandTrack t = track_with({true, true, false, false, true, true});
  const GapReport r = fill_gaps(t, 0.5);
  EXPECT_EQ(r.gaps_filled, 1u);
  EXPECT_EQ(r.samples_filled, 2u);
  EXPECT_NEAR(r.longest_gap, 0.3, 1e-12);
  const HandSample& s = t.samples[2];
  EXPECT_TRUE(s.interpolated);
  EXPECT_FALSE(s.valid);
  EXPECT_NEAR((s.wrist - Vec3(2, 4, 0)).norm(), 0, 1e-12);  // linear
  EXPECT_NEAR(angular_distance(s.hand, quat_z(0.4)), 0, 1e-12);  // from the angles lerped (a paper track)
  EXPECT_NEAR(s.euler.yaw, 0.4, 1e-12);
  EXPECT_TRUE(s.grasp);  // held from before the gap (sample 1 was closed)
  EXPECT_TRUE(t.samples[3].grasp);
  EXPECT_NEAR(t.samples[3].thumb_index, 0.03, 1e-12);
}

TEST(GapFilling, RefusesGapsLongerThanTheLimit) {
  HandTrack t = track_with({true, false, false, false, false, false, true});
  try {
    fill_gaps(t, 0.5);
    FAIL() << "a 0.6 s gap passed a 0.5 s limit";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "track");
    EXPECT_NE(std::string(e.what()).find("0.600 s"), std::string::npos) << e.what();
  }
  HandTrack ok = track_with({true, false, false, false, false, false, true});
  EXPECT_NO_THROW(fill_gaps(ok, 0.6));
}

TEST(GapFilling, TrimsLeadingAndTrailingGaps) {
  HandTrack t = track_with({false, false, true, true, true, false});
  const GapReport r = fill_gaps(t, 0.5);
  EXPECT_EQ(r.samples_trimmed, 3u);
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_NEAR(t.samples.front().t, 0.2, 1e-12);
}

TEST(GapFilling, NoHandIsAnError) {
  HandTrack t = track_with({false, true, false});
  EXPECT_THROW(fill_gaps(t, 1.0), InputError);
}

// The orientation is one fact: a filled sample's angles are its hand's, for either feature, and
// stay unwrapped across a gap where the yaw passes pi (near the angles lerped: slerp is not a
// per-angle lerp when all three change).
TEST(GapFilling, AFilledSamplesAnglesAreItsHands) {
  for (OrientationFeature feature : {OrientationFeature::paper, OrientationFeature::palm}) {
    HandTrack t;
    t.orientation_feature = feature;
    for (int i = 0; i < 6; ++i) {
      HandSample s;
      s.t = 0.1 * i;
      s.valid = i != 2 && i != 3;
      s.euler = {2.8 + 0.15 * i, 0.3 - 0.1 * i, 0.2 * i};  // unwrapped: the yaw goes past pi
      s.hand = quat_from_euler(s.euler);
      t.samples.push_back(s);
    }
    fill_gaps(t, 0.5);
    for (std::size_t i : {2u, 3u}) {
      const HandSample& s = t.samples[i];
      EXPECT_NEAR(angular_distance(quat_from_euler(s.euler), s.hand), 0, 1e-9) << to_string(feature) << " sample " << i;
      EXPECT_NEAR(s.euler.yaw, 2.8 + 0.15 * static_cast<double>(i), 0.1) << to_string(feature) << " sample " << i;
    }
  }
}
