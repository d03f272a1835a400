// The grasp schedule: fixed thresholds, the automatic threshold, hysteresis and dwell.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "learn/features/grasp_schedule.hpp"

using namespace mimic;

namespace {

struct Signal {
  std::vector<double> t, d;
  std::unique_ptr<bool[]> observed;
  std::span<const bool> seen() const { return {observed.get(), d.size()}; }
};

// 10 Hz samples of the given distances (metres), all observed.
Signal signal(const std::vector<double>& d) {
  Signal s;
  s.d = d;
  for (std::size_t i = 0; i < d.size(); ++i) s.t.push_back(0.1 * static_cast<double>(i));
  s.observed.reset(new bool[d.size()]);
  for (std::size_t i = 0; i < d.size(); ++i) s.observed[i] = true;
  return s;
}

std::string flags(const GraspSchedule& g) {
  std::string out;
  for (bool c : g.closed) out += c ? '1' : '0';
  return out;
}

// "1" x n, "0" x m, ...: a flag pattern built run by run.
std::string pattern(std::initializer_list<std::pair<int, char>> runs) {
  std::string out;
  for (auto [n, c] : runs) out.append(static_cast<std::size_t>(n), c);
  return out;
}

std::vector<double> steps(std::initializer_list<std::pair<int, double>> runs) {
  std::vector<double> d;
  for (auto [n, v] : runs) d.insert(d.end(), static_cast<std::size_t>(n), v);
  return d;
}

}  // namespace

TEST(GraspSchedule, FixedThresholdIsThePapers) {
  const Signal s = signal(steps({{5, 0.12}, {5, 0.05}, {5, 0.12}}));
  const GraspSchedule g = grasp_schedule(s.t, s.d, s.seen(), {0.10, std::nullopt, 0.3});
  EXPECT_FALSE(g.automatic);
  EXPECT_DOUBLE_EQ(g.close_below, 0.10);
  EXPECT_EQ(flags(g), "000001111100000");
}

TEST(GraspSchedule, AutoSplitsARealHandsLevelsThatThePapersThresholdCannot) {
  // An open hand at 7.5 cm and a whole-hand grasp at 4 cm (the real recordings' levels): the
  // paper's 0.10 m would call the whole demonstration closed.
  const Signal s = signal(steps({{8, 0.075}, {20, 0.040}, {8, 0.075}}));
  const GraspSchedule g = grasp_schedule(s.t, s.d, s.seen(), {});
  EXPECT_TRUE(g.automatic);
  // 35 % of the way down from the open level, the release a fifth of the gap above it.
  EXPECT_NEAR(g.close_below, 0.075 - kDistanceLevels.close_fraction * 0.035, 1e-12);
  EXPECT_NEAR(g.open_above, g.close_below + 0.2 * 0.035, 1e-12);
  EXPECT_EQ(flags(g), pattern({{8, '0'}, {20, '1'}, {8, '0'}}));
  const GraspSchedule paper = grasp_schedule(s.t, s.d, s.seen(), {0.10, std::nullopt, 0.3});
  EXPECT_EQ(flags(paper), pattern({{36, '1'}}));
}

TEST(GraspSchedule, HysteresisKeepsANoisyClosedHandClosed) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.004);
  std::vector<double> d = steps({{10, 0.08}, {30, 0.03}});
  for (std::size_t i = 10; i < d.size(); ++i) d[i] += noise(rng);
  const Signal probe = signal(d);
  const GraspSchedule levels = grasp_schedule(probe.t, probe.d, probe.seen(), {std::nullopt, std::nullopt, 0.0});
  ASSERT_GT(levels.open_above, levels.close_below + 0.005);
  // One frame seen half open: inside the band between the close and the reopen thresholds.
  d[20] = 0.5 * (levels.close_below + levels.open_above);
  const Signal s = signal(d);
  const GraspSchedule g = grasp_schedule(s.t, s.d, s.seen(), {std::nullopt, std::nullopt, 0.0});
  EXPECT_EQ(flags(g), pattern({{10, '0'}, {30, '1'}}));
  // Without the band (a fixed threshold, no release above it) that frame opens the gripper.
  const GraspSchedule bare = grasp_schedule(s.t, s.d, s.seen(), {g.close_below, std::nullopt, 0.0});
  EXPECT_EQ(flags(bare), pattern({{10, '0'}, {10, '1'}, {1, '0'}, {19, '1'}}));
}

TEST(GraspSchedule, ACloseOrReleaseShorterThanTheDwellIsIgnored) {
  // A 0.2 s close while open and a 0.2 s release while closed (10 Hz): both ignored at 0.3 s;
  // kept with a dwell of 0.1 s. A state at either end is kept, however short.
  const std::vector<double> d = steps({{1, 0.02}, {9, 0.12}, {2, 0.02}, {9, 0.12}, {15, 0.02}, {2, 0.12}, {10, 0.02}, {1, 0.12}});
  const Signal s = signal(d);
  const GraspSchedule g = grasp_schedule(s.t, s.d, s.seen(), {0.10, std::nullopt, 0.3});
  EXPECT_EQ(flags(g), pattern({{1, '1'}, {20, '0'}, {27, '1'}, {1, '0'}}));
  const GraspSchedule quick = grasp_schedule(s.t, s.d, s.seen(), {0.10, std::nullopt, 0.1});
  EXPECT_EQ(flags(quick), pattern({{1, '1'}, {9, '0'}, {2, '1'}, {9, '0'}, {15, '1'}, {2, '0'}, {10, '1'}, {1, '0'}}));
}

TEST(GraspSchedule, AStateHeldExactlyTheDwellIsKept) {
  // 3 frames at 10 Hz and 9 at 30 Hz are 0.3 s however the sums of 0.1 round, at every offset.
  for (const double fps : {10.0, 30.0}) {
    const int held = static_cast<int>(fps * 0.3 + 0.5);
    for (int offset = 1; offset < 40; ++offset) {
      std::vector<double> d(static_cast<std::size_t>(offset), 0.12);
      d.insert(d.end(), static_cast<std::size_t>(held), 0.02);
      d.insert(d.end(), 10, 0.12);
      Signal s = signal(d);
      for (std::size_t i = 0; i < d.size(); ++i) s.t[i] = static_cast<double>(i) / fps;
      const GraspSchedule g = grasp_schedule(s.t, s.d, s.seen(), {0.10, std::nullopt, 0.3});
      EXPECT_TRUE(g.closed[static_cast<std::size_t>(offset)]) << fps << " fps, offset " << offset;
    }
  }
}

TEST(GraspSchedule, OneGripThroughoutHasNoTransition) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.005);
  std::vector<double> held(40, 0.04), open(40, 0.09);
  for (auto& v : held) v += noise(rng);
  for (auto& v : open) v += noise(rng);
  const Signal h = signal(held), o = signal(open);
  EXPECT_EQ(flags(grasp_schedule(h.t, h.d, h.seen(), {})), std::string(40, '1'));
  EXPECT_EQ(flags(grasp_schedule(o.t, o.d, o.seen(), {})), std::string(40, '0'));
}

TEST(GraspSchedule, UnobservedSamplesDoNotChooseTheThreshold) {
  Signal s = signal(steps({{10, 0.09}, {10, 0.04}, {10, 0.0}}));
  for (std::size_t i = 20; i < 30; ++i) s.observed[i] = false;  // interpolated zeros
  const GraspSchedule g = grasp_schedule(s.t, s.d, s.seen(), {});
  EXPECT_NEAR(g.close_below, 0.09 - kDistanceLevels.close_fraction * 0.05, 1e-12);
}

TEST(GraspSchedule, AppliedToATrackSetsFlagsAndThresholds) {
  HandTrack track;
  for (int i = 0; i < 30; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = true;
    s.thumb_index = i < 10 ? 0.08 : 0.03;
    track.samples.push_back(s);
  }
  const GraspSchedule g = apply_grasp_schedule(track, {});
  EXPECT_TRUE(track.grasp_threshold_auto);
  EXPECT_DOUBLE_EQ(track.grasp_threshold, g.close_below);
  EXPECT_DOUBLE_EQ(track.grasp_release_threshold, g.open_above);
  EXPECT_FALSE(track.samples[9].grasp);
  EXPECT_TRUE(track.samples[10].grasp);
}

TEST(GraspSchedule, APowerGraspReadsInTheHandsOpeningNotInTheThumbIndexDistance) {
  // A whole-hand grasp of a large object: the fingers wrap it (opening 0.93 -> 0.62) while the
  // thumb and index tips stay 9.5-11 cm apart.
  HandTrack track;
  for (int i = 0; i < 40; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = true;
    const bool held = i >= 15 && i < 32;
    s.hand_opening = (held ? 0.62 : 0.93) + 0.01 * ((i * 7) % 3 - 1);
    s.thumb_index = (held ? 0.095 : 0.109) + 0.002 * ((i * 5) % 3 - 1);
    track.samples.push_back(s);
  }
  HandTrack by_shape = track;
  by_shape.grasp_measure = GraspMeasure::shape;
  apply_grasp_schedule(by_shape, {});
  for (const HandSample& s : by_shape.samples) EXPECT_FALSE(s.grasp);  // under 2.5 cm apart: "one grip", open
  track.grasp_measure = GraspMeasure::closure;
  const GraspSchedule g = apply_grasp_schedule(track, {});
  EXPECT_EQ(flags(g), pattern({{15, '0'}, {17, '1'}, {8, '0'}}));
  // The split of the opening's levels, 35 % of the way down from the open one.
  EXPECT_NEAR(g.close_below, 0.93 - kOpeningLevels.close_fraction * 0.31, 0.01);
}

TEST(GraspSchedule, OneGripThroughoutOfTheWholeHand) {
  // Open throughout (a relaxed hand: 0.72) and closed throughout (around a 10 cm object and tighter).
  for (auto [level, closed] : {std::pair(0.72, false), std::pair(0.55, true)}) {
    HandTrack track;
    track.grasp_measure = GraspMeasure::closure;
    for (int i = 0; i < 20; ++i) {
      HandSample s;
      s.t = 0.1 * i;
      s.valid = true;
      s.hand_opening = level + 0.02 * ((i * 7) % 3 - 1);
      track.samples.push_back(s);
    }
    const GraspSchedule g = apply_grasp_schedule(track, {});
    EXPECT_EQ(flags(g), std::string(20, closed ? '1' : '0')) << level;
    EXPECT_DOUBLE_EQ(g.close_below, kOpeningLevels.constant_split);
  }
}

TEST(GraspSchedule, ASampleWithoutAnOpeningHoldsItsState) {
  HandTrack track;
  track.grasp_measure = GraspMeasure::closure;
  for (int i = 0; i < 30; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = true;
    if (i != 20) s.hand_opening = i < 10 ? 0.9 : 0.55;
    track.samples.push_back(s);
  }
  apply_grasp_schedule(track, {});
  EXPECT_TRUE(track.samples[20].grasp);
  EXPECT_FALSE(track.samples[9].grasp);
  EXPECT_TRUE(track.samples[10].grasp);
}

namespace {

// A closing demonstration at 10 Hz: the hand comes down (its wrist 1 cm lower each frame from
// frame 5, slowing from frame 10 and at rest from `rest`), its opening falling from 0.9 by 0.04 a
// frame over frames 10-19 (closed 0.5 from 20), then the hand lifts from frame 25.
HandTrack closing_hand(int rest) {
  HandTrack track;
  track.grasp_measure = GraspMeasure::closure;
  double z = 0.3, speed = 0;
  for (int i = 0; i < 40; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = true;
    s.hand_opening = i < 10 ? 0.9 : std::max(0.5, 0.9 - 0.04 * (i - 9));
    speed = i < 5 ? 0.0 : i < 10 ? 0.01 : i < rest ? 0.01 * (rest - i) / (rest - 9) : i < 25 ? 0.0 : -0.02;
    z -= speed;
    s.wrist = Vec3(0.4, 0.0, z);
    track.samples.push_back(s);
  }
  return track;
}

int first_closed(const HandTrack& track) {
  for (std::size_t i = 0; i < track.samples.size(); ++i)
    if (track.samples[i].grasp) return static_cast<int>(i);
  return -1;
}

}  // namespace

// The first frame whose opening is under the split: where the threshold is crossed.
int crossing(const HandTrack& track, double close_below) {
  for (std::size_t i = 0; i < track.samples.size(); ++i)
    if (*track.samples[i].hand_opening < close_below) return static_cast<int>(i);
  return -1;
}

TEST(GraspSchedule, TheGripperClosesWhereTheHandStopsApproachingNotMidClosing) {
  // The split (35 % of the way down) is crossed mid-closing; the hand still sinks onto the
  // object until frame 17: the gripper closes there, and stays closed to the end.
  HandTrack track = closing_hand(17);
  const GraspSchedule g = apply_grasp_schedule(track, {});
  ASSERT_TRUE(g.automatic);
  const int crossed = crossing(track, g.close_below);
  ASSERT_GE(crossed, 11);
  ASSERT_LE(crossed, 15);
  EXPECT_EQ(first_closed(track), 17);
  for (int i = 17; i < 40; ++i) EXPECT_TRUE(track.samples[static_cast<std::size_t>(i)].grasp) << i;
  // A hand at rest while it closes presses nothing: the crossing stands.
  HandTrack still = closing_hand(17);
  for (HandSample& s : still.samples) s.wrist = Vec3(0.4, 0.0, 0.2);
  apply_grasp_schedule(still, {});
  EXPECT_EQ(first_closed(still), crossed);
}

TEST(GraspSchedule, TheGripperClosesWhereTheFingersStopClosingIfTheHandStillSinks) {
  // The fingers are closed (their opening at its least, 0.5) from frame 19; the hand sinks on to
  // frame 24, carrying what it holds.
  HandTrack track = closing_hand(24);
  apply_grasp_schedule(track, {});
  EXPECT_EQ(first_closed(track), 19);
}

TEST(GraspSchedule, AFixedThresholdClosesWhereItIsCrossed) {
  // The user's rule (the paper's form) is followed as it is.
  HandTrack track = closing_hand(17);
  apply_grasp_schedule(track, {0.75, std::nullopt, 0.3, kOpeningLevels});
  EXPECT_EQ(first_closed(track), crossing(track, 0.75));
  EXPECT_EQ(first_closed(track), 13);
}
