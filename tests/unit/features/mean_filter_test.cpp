// Property tests of the mean filter (randomized signals, fixed seeds).
#include <gtest/gtest.h>

#include <numbers>
#include <random>
#include <vector>

#include "learn/features/track/gap_filling.hpp"
#include "learn/features/track/mean_filter.hpp"

using namespace mimic;

namespace {
std::vector<double> random_signal(std::mt19937& rng, std::size_t n) {
  std::normal_distribution<double> d(0, 1);
  std::vector<double> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}
}  // namespace

TEST(MeanFilter, ConstantSignalUnchanged) {
  for (int k = 1; k <= 12; ++k) {
    std::vector<double> in(37, 4.25), out(37);
    mean_filter(in, out, k);
    for (double v : out) EXPECT_NEAR(v, 4.25, 1e-12) << "k=" << k;
  }
}

TEST(MeanFilter, WindowOneIsIdentity) {
  std::mt19937 rng(1);
  const auto in = random_signal(rng, 50);
  std::vector<double> out(in.size());
  mean_filter(in, out, 1);
  EXPECT_EQ(in, out);
}

TEST(MeanFilter, InteriorIsTheExactWindowAverage) {
  std::mt19937 rng(2);
  const auto in = random_signal(rng, 60);
  std::vector<double> out(in.size());
  mean_filter(in, out, 5);  // odd: plain average of 5
  for (std::size_t i = 2; i + 2 < in.size(); ++i)
    EXPECT_NEAR(out[i], (in[i - 2] + in[i - 1] + in[i] + in[i + 1] + in[i + 2]) / 5, 1e-12);
  mean_filter(in, out, 10);  // even (the paper's k): 11 samples, half weight at both ends
  for (std::size_t i = 5; i + 5 < in.size(); ++i) {
    double s = 0.5 * (in[i - 5] + in[i + 5]);
    for (std::size_t j = i - 4; j <= i + 4; ++j) s += in[j];
    EXPECT_NEAR(out[i], s / 10, 1e-12);
  }
}

TEST(MeanFilter, StraightLinesPassUnchangedInTheInterior) {
  // Centred windows: no lag, so a ramp is unchanged wherever the window fits.
  std::vector<double> in(40), out(40);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = 0.3 - 0.02 * static_cast<double>(i);
  for (int k : {2, 3, 10, 11}) {
    mean_filter(in, out, k);
    const auto h = static_cast<std::size_t>(k / 2);
    for (std::size_t i = h; i + h < in.size(); ++i) EXPECT_NEAR(out[i], in[i], 1e-12) << "k=" << k;
  }
}

TEST(MeanFilter, EndsAverageTheMirroredSignal) {
  // d c b a | a b c d: output 0 with k = 5 averages x2, x1, x0, x0, x1 (... x1 x0 | x0 x1 x2).
  const std::vector<double> in = {1, 2, 4, 8, 16, 32};
  std::vector<double> out(in.size());
  mean_filter(in, out, 5);
  EXPECT_NEAR(out[0], (2 + 1 + 1 + 2 + 4) / 5.0, 1e-12);
  EXPECT_NEAR(out[1], (1 + 1 + 2 + 4 + 8) / 5.0, 1e-12);
  EXPECT_NEAR(out[5], (8 + 16 + 32 + 32 + 16) / 5.0, 1e-12);
  // The noise at the ends is reduced as much as inside (the start and goal a DMP learns from).
  std::mt19937 rng(5);
  double var_raw = 0, var_end = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const auto x = random_signal(rng, 30);
    std::vector<double> y(x.size());
    mean_filter(x, y, 10);
    var_raw += x[0] * x[0];
    var_end += y[0] * y[0];
  }
  EXPECT_LT(var_end, var_raw / 4);
}

TEST(MeanFilter, ReducesNoiseAndHandlesShortSignals) {
  std::mt19937 rng(3);
  const auto in = random_signal(rng, 400);
  std::vector<double> out(in.size());
  mean_filter(in, out, 10);
  double var_in = 0, var_out = 0;
  for (std::size_t i = 20; i + 20 < in.size(); ++i) {
    var_in += in[i] * in[i];
    var_out += out[i] * out[i];
  }
  EXPECT_LT(var_out, var_in / 5);
  std::vector<double> tiny = {1, 2}, tiny_out(2);
  mean_filter(tiny, tiny_out, 10);  // the window is longer than the signal: mirrored again
  EXPECT_GT(tiny_out[0], 1);
  EXPECT_LT(tiny_out[1], 2);
  EXPECT_NEAR(tiny_out[0] + tiny_out[1], 3, 1e-12);
}

TEST(MeanFilter, SmoothTrackFiltersUnwrappedAngles) {
  HandTrack t;
  for (int i = 0; i < 30; ++i) {
    HandSample s;
    s.t = i / 30.0;
    s.valid = true;
    // Yaw crossing +-pi: wrapped values jump by 2 pi, the filter must not average across the jump.
    double yaw = 3.0 + 0.02 * i;
    if (yaw > std::numbers::pi) yaw -= 2 * std::numbers::pi;
    s.euler = {yaw, 0.1, 0.0};
    s.hand = quat_from_euler(s.euler);
    s.wrist = Vec3(0.01 * i, 0, 0);
    s.thumb_index = 0.05;
    t.samples.push_back(s);
  }
  const HandTrack f = smooth_track(t, 10);
  EXPECT_EQ(f.filter_window, 10);
  for (std::size_t i = 1; i < f.samples.size(); ++i)
    EXPECT_LT(std::abs(f.samples[i].euler.yaw - f.samples[i - 1].euler.yaw), 0.03);
  for (std::size_t i = 5; i + 5 < f.samples.size(); ++i) {
    EXPECT_NEAR(f.samples[i].euler.yaw, 3.0 + 0.02 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(f.samples[i].wrist.x(), 0.01 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR(angular_distance(f.samples[i].hand, t.samples[i].hand), 0, 1e-9);
  }
}

TEST(MeanFilter, QuaternionsAverageToTheirMeanRotation) {
  // Three rotations 60 degrees about three different axes: the window's output is the rotation at
  // which they average to none (the Karcher mean), not one tangent-space step from the middle one.
  const std::vector<Quat> in = {quat_x(1.05), quat_y(1.05), quat_z(1.05)};
  std::vector<Quat> out(3);
  mean_filter_quaternions(in, out, 3);
  Vec3 r = Vec3::Zero();
  for (const Quat& q : in) r += quat_log(out[1].conjugate() * q) / 3;
  EXPECT_LT(r.norm(), 1e-12);
  // Symmetric about the diagonal: the mean turns about (1, 1, 1).
  const Vec3 axis = quat_log(out[1]).normalized();
  EXPECT_NEAR(axis.dot(Vec3(1, 1, 1).normalized()), 1, 1e-9);
}

TEST(MeanFilter, SmoothTrackAveragesAPalmTracksRotations) {
  HandTrack t;
  t.orientation_feature = OrientationFeature::palm;
  for (int i = 0; i < 9; ++i) {
    HandSample s;
    s.t = i / 10.0;
    s.valid = true;
    s.hand = quat_z(0.1 * i) * quat_x(i % 2 ? 0.2 : -0.2);  // a turn with a tremor about x
    s.euler = euler_from_quat(s.hand);
    s.hand_opening = i < 4 ? 0.9 : 0.6;
    t.samples.push_back(s);
  }
  const HandTrack f = smooth_track(t, 3);
  for (std::size_t i = 1; i + 1 < f.samples.size(); ++i) {
    Vec3 r = Vec3::Zero();
    for (std::size_t j = i - 1; j <= i + 1; ++j) r += quat_log(f.samples[i].hand.conjugate() * t.samples[j].hand) / 3;
    EXPECT_LT(r.norm(), 1e-12) << i;
    EXPECT_LT(angular_distance(quat_from_euler(f.samples[i].euler), f.samples[i].hand), 1e-9) << i;
  }
  EXPECT_NEAR(*f.samples[4].hand_opening, (0.9 + 0.6 + 0.6) / 3, 1e-12);  // the opening is filtered too
}
