// The 3D hand: MediaPipe's metric shape placed by depth votes; the wall behind outvoted.
#include <gtest/gtest.h>

#include <vector>

#include "learn/features/hand/hand_fit.hpp"
#include "learn/features/track/track_plausibility.hpp"

using namespace mimic;

namespace {

// A flat-ish right hand, 19 cm long, in metres around its centre (x right, y down, z away).
std::array<Vec3, 21> shape() {
  std::array<Vec3, 21> w;
  w[0] = {0, 0.07, 0.01};
  for (int i = 1; i <= 4; ++i) w[i] = {-0.025 - 0.012 * i, 0.06 - 0.02 * i, 0.005 * i};
  for (int f = 0; f < 4; ++f)
    for (int j = 0; j < 4; ++j) w[5 + 4 * f + j] = {-0.02 + 0.014 * f, -0.02 * j, -0.004 * j};
  return w;
}

PinholeCamera camera() {
  PinholeCamera c;
  c.fx = c.fy = 574, c.cx = 319.5, c.cy = 239.5, c.width = 640, c.height = 480;
  return c;
}

struct Scene {
  std::vector<std::uint16_t> depth;  // millimetres
  HandObservation hand;
  std::array<Vec3, 21> joints;       // true joint centres, optical frame
};

// The hand with its centre at `centre` (optical frame, metres), scale `scale`; depth image: the
// skin over each joint (below_skin nearer), a wall at `wall` m elsewhere. `on_wall` landmarks
// read the wall (their pixels just off the silhouette).
Scene render(const Vec3& centre, double scale, double wall, const std::vector<int>& on_wall) {
  Scene s;
  const PinholeCamera cam = camera();
  s.depth.assign(640 * 480, static_cast<std::uint16_t>(wall * 1000));
  s.hand.world = shape();
  for (int i = 0; i < 21; ++i) {
    s.joints[i] = centre + scale * (*s.hand.world)[i];
    s.hand.px[i] = cam.project(s.joints[i]);
    const bool wall_pixel = std::find(on_wall.begin(), on_wall.end(), i) != on_wall.end();
    const double skin = s.joints[i].z() - below_skin(i);
    const int x = static_cast<int>(s.hand.px[i].x()), y = static_cast<int>(s.hand.px[i].y());
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        s.depth[(y + dy) * 640 + x + dx] = static_cast<std::uint16_t>((wall_pixel ? wall : skin) * 1000 + 0.5);
  }
  return s;
}

// n samples 0.1 s apart, each valid and then shaped by `each(i, sample)`.
template <class F>
HandTrack track_of(int n, F each) {
  HandTrack track;
  for (int i = 0; i < n; ++i) {
    HandSample s;
    s.t = 0.1 * i;
    s.valid = true;
    each(i, s);
    track.samples.push_back(s);
  }
  return track;
}

DepthImageView view(const Scene& s) { return {s.depth.data(), 640, 480, 640, 0.001}; }

CameraModel model() {
  CameraModel m;
  m.intrinsics = camera();
  return m;
}

}  // namespace

TEST(HandFit, PlacesTheMetricShapeWhereTheDepthIsAndReportsWhoAgreed) {
  const Scene s = render({0.10, -0.05, 1.40}, 1.0, 2.0, {});
  const auto fit = fit_hand(s.hand, skin_depths(s.hand, view(s)), model());
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->agreed, 21);
  EXPECT_NEAR(fit->scale, 1.0, 0.01);
  for (int i = 0; i < 21; ++i) EXPECT_LT((fit->joints[i] - s.joints[i]).norm(), 0.003) << i;
  // The visible wrist: the skin over the wrist joint, on the wrist's ray.
  EXPECT_NEAR(fit->visible_wrist.z(), s.joints[0].z() - below_skin(0), 0.003);
}

TEST(HandFit, LandmarksOnTheWallBehindAreOutvoted) {
  // Eight landmarks (fingertips and the thumb) read the wall 60 cm behind, as on a small hand.
  const std::vector<int> off = {4, 8, 12, 16, 20, 3, 7, 11};
  const Scene s = render({-0.05, 0.02, 1.40}, 1.0, 2.0, off);
  const auto fit = fit_hand(s.hand, skin_depths(s.hand, view(s)), model());
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->agreed, 13);
  for (int i = 0; i < 21; ++i) EXPECT_LT((fit->joints[i] - s.joints[i]).norm(), 0.005) << i;
}

TEST(HandFit, TheExpectedScaleChoosesTheHandOverALargerGroupOnTheWall) {
  // Most landmarks on the wall (blur, depth registered off colour): the largest group is the
  // wall and makes the hand 40 % too large; the hand's known size picks the right group.
  const std::vector<int> off = {4, 8, 12, 16, 20, 3, 7, 11, 15, 19, 2, 6, 10, 14};
  const Scene s = render({0.0, 0.0, 1.40}, 1.0, 2.0, off);
  const SkinDepths skin = skin_depths(s.hand, view(s));
  const auto largest = fit_hand(s.hand, skin, model());
  ASSERT_TRUE(largest);
  EXPECT_GT(largest->scale, 1.3);
  const auto known = fit_hand(s.hand, skin, model(), {}, 1.0);
  ASSERT_TRUE(known);
  EXPECT_NEAR(known->scale, 1.0, 0.02);
  EXPECT_LT((known->joints[0] - s.joints[0]).norm(), 0.005);
}

TEST(HandFit, TooFewAgreeingLandmarksIsNoFit) {
  Scene s = render({0.0, 0.0, 1.0}, 1.0, 2.0, {});
  std::fill(s.depth.begin(), s.depth.end(), 0);  // no depth anywhere
  EXPECT_FALSE(fit_hand(s.hand, skin_depths(s.hand, view(s)), model()));
}

TEST(HandFit, TwoDimensionalLandmarksKeepTheirOwnDepth) {
  Scene s = render({0.0, 0.0, 1.0}, 1.0, 3.0, {8});
  s.hand.world.reset();  // landmarks given by a recording: pixels only
  const auto fit = fit_hand(s.hand, skin_depths(s.hand, view(s)), model());
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->agreed, 20);
  EXPECT_NEAR(fit->joints[5].z(), s.joints[5].z(), 0.003);
  EXPECT_LT(fit->joints[8].z(), 1.2);  // the tip on the wall takes the hand's depth
}

TEST(TrackPlausibility, AJumpOntoTheWallIsAGapBeforeFiltering) {
  HandTrack track = track_of(20, [](int i, HandSample& s) {
    s.wrist = {1.4 + 0.01 * i, 0, 1.0};
    if (i == 7 || i == 12) s.wrist.x() += 0.7;  // 7 m/s
  });
  const PlausibilityReport r = reject_implausible(track, {});
  EXPECT_EQ(r.too_fast, 2u);
  EXPECT_FALSE(track.samples[7].valid);
  EXPECT_EQ(track.samples[7].gap, GapReason::too_fast);
  EXPECT_EQ(track.samples[12].gap, GapReason::too_fast);
  EXPECT_TRUE(track.samples[8].valid);
}

TEST(TrackPlausibility, AWrongFirstFrameDoesNotCondemnTheRest) {
  HandTrack track = track_of(10, [](int i, HandSample& s) { s.wrist = {i == 0 ? 2.1 : 1.4, 0, 1.0}; });
  EXPECT_EQ(reject_implausible(track, {}).too_fast, 1u);
  EXPECT_EQ(track.samples[0].gap, GapReason::too_fast);
  for (int i = 1; i < 10; ++i) EXPECT_TRUE(track.samples[i].valid);
}

TEST(TrackPlausibility, AHandOfTheWrongSizeIsNotHandShaped) {
  HandTrack track = track_of(10, [](int i, HandSample& s) { s.hand_scale = i == 4 ? 1.5 : 1.0; });
  EXPECT_EQ(reject_implausible(track, {}).not_hand_shaped, 1u);
  EXPECT_EQ(track.samples[4].gap, GapReason::not_hand_shaped);
  HandJoints wide;
  wide.fill(Vec3::Zero());
  wide[5] = {0.30, 0, 0};  // index knuckle 30 cm from the wrist
  wide[17] = {0.08, 0, 0};
  EXPECT_FALSE(hand_shaped(wide));
  wide[5] = {0.09, 0.02, 0};
  EXPECT_TRUE(hand_shaped(wide));
}
