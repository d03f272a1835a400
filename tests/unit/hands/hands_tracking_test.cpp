// Tracking (video) mode: ROIs from the previous frame's landmarks, the palm detector only when a
// hand is missing; and the landmark-to-ROI geometry it relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "learn/hands/hand_landmarker.hpp"
#include "learn/imageio/image_file.hpp"
#include "learn/hands/roi.hpp"
#include "tests/support/test_paths.hpp"

namespace mimic::hands {
namespace {

std::shared_ptr<const HandModels> models() {
  static const auto m = HandModels::load(test::models_dir(), ModelComplexity::full);
  return m;
}

// `src` pasted at (x0, y0) on a 640x480 light-gray frame: a hand moving across a camera view.
RgbImage on_frame(const RgbImage& src, int x0, int y0) {
  RgbImage out;
  out.width = 640, out.height = 480;
  out.pixels.assign(640 * 480 * 3, 230);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x)
      if (x + x0 >= 0 && x + x0 < 640 && y + y0 >= 0 && y + y0 < 480)
        std::copy_n(src.pixels.data() + (static_cast<std::size_t>(y) * src.width + x) * 3, 3,
                    out.pixels.data() + (static_cast<std::size_t>(y + y0) * 640 + x + x0) * 3);
  return out;
}

double max_xy_diff(const HandLandmarks& a, const HandLandmarks& b) {
  double worst = 0;
  for (int i = 0; i < kHandLandmarks; ++i) worst = std::max({worst, std::abs(a.image[i].x() - b.image[i].x()), std::abs(a.image[i].y() - b.image[i].y())});
  return worst;
}

TEST(HandsTracking, PalmDetectorRunsOnlyUntilEveryHandIsTracked) {
  const auto image = read_image(test::testdata_dir() + "/hands/thumbs_up.jpg");
  HandLandmarkerOptions o;
  o.max_hands = 1;
  HandLandmarker tracker(models(), o);
  HandLandmarker still(models(), o);
  const auto reference = still.detect(image.view());
  ASSERT_EQ(reference.hands.size(), 1u);
  for (int frame = 0; frame < 5; ++frame) {
    const auto r = tracker.track(image.view());
    EXPECT_EQ(r.palm_detector_ran, frame == 0) << frame;
    ASSERT_EQ(r.hands.size(), 1u) << frame;
    // The landmark-derived ROI differs from the palm's a little; the hand stays where it is.
    EXPECT_LT(max_xy_diff(r.hands[0], reference.hands[0]), 0.01) << frame;
  }
  // With room for a second hand, MediaPipe keeps looking for it every frame.
  HandLandmarker two(models(), {});
  two.track(image.view());
  EXPECT_TRUE(two.track(image.view()).palm_detector_ran);
}

TEST(HandsTracking, FollowsAMovingHandAndRedetectsAfterLosingIt) {
  const auto photo = read_image(test::testdata_dir() + "/hands/thumbs_up.jpg");
  const auto empty = read_image(test::testdata_dir() + "/hands/nohand_gray_640x480.png");
  HandLandmarkerOptions o;
  o.max_hands = 1;
  HandLandmarker tracker(models(), o);
  const auto image = on_frame(photo, 40, 20);
  const auto first = tracker.track(image.view());
  ASSERT_EQ(first.hands.size(), 1u);
  // 4 px per frame to the right and 2 px down, 10 frames: the hand is followed without detection.
  HandsResult last;
  for (int frame = 1; frame <= 10; ++frame) {
    const auto moved = on_frame(photo, 40 + 4 * frame, 20 + 2 * frame);
    last = tracker.track(moved.view());
    ASSERT_EQ(last.hands.size(), 1u) << frame;
    EXPECT_FALSE(last.palm_detector_ran) << frame;
  }
  const double dx = (last.hands[0].image[0].x() - first.hands[0].image[0].x()) * image.width;
  const double dy = (last.hands[0].image[0].y() - first.hands[0].image[0].y()) * image.height;
  EXPECT_NEAR(dx, 40, 4);
  EXPECT_NEAR(dy, 20, 4);
  // Lost: no hand, then the palm detector finds it again.
  EXPECT_TRUE(tracker.track(empty.view()).hands.empty());
  const auto again = tracker.track(image.view());
  EXPECT_TRUE(again.palm_detector_ran);
  EXPECT_EQ(again.hands.size(), 1u);
}

// Half the size, each pixel the mean of a 2x2 block.
RgbImage halved(const RgbImage& src) {
  RgbImage out;
  out.width = src.width / 2, out.height = src.height / 2;
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  auto at = [&](int x, int y, int c) { return src.pixels[(static_cast<std::size_t>(y) * src.width + x) * 3 + c]; };
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c)
        out.pixels[(static_cast<std::size_t>(y) * out.width + x) * 3 + c] = static_cast<std::uint8_t>(
            (at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + at(2 * x, 2 * y + 1, c) + at(2 * x + 1, 2 * y + 1, c) + 2) / 4);
  return out;
}

// `b` pasted over `a` at (x0, y0).
RgbImage pasted(RgbImage a, const RgbImage& b, int x0, int y0) {
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x)
      std::copy_n(b.pixels.data() + (static_cast<std::size_t>(y) * b.width + x) * 3, 3,
                  a.pixels.data() + (static_cast<std::size_t>(y + y0) * a.width + x + x0) * 3);
  return a;
}

// The search for a second hand in the background: the palms found on frame k join frame k + 2,
// always, so two runs give the same hands; in the frame (the default), they join frame k.
TEST(HandsTracking, ABackgroundSearchAddsTheSecondHandTwoFramesOnDeterministically) {
  const auto a = halved(read_image(test::testdata_dir() + "/hands/thumbs_up.jpg"));
  const auto b = halved(read_image(test::testdata_dir() + "/hands/victory.jpg"));
  const auto one = on_frame(b, 0, 270);
  const auto two = pasted(one, a, 380, 0);  // where the palm detector finds both at this size
  HandLandmarker still(models(), {});
  ASSERT_EQ(still.detect(two.view()).hands.size(), 2u) << "the test frame must show two hands";

  // Frames 0-2 show one hand, frames 3-7 two; a search every 3rd frame starts on frame 3.
  auto run = [&](bool background) {
    HandLandmarkerOptions o;
    o.search_every = 3;
    o.search_in_background = background;
    HandLandmarker tracker(models(), o);
    std::vector<HandsResult> results;
    for (int frame = 0; frame < 8; ++frame) results.push_back(tracker.track((frame < 3 ? one : two).view()));
    return results;
  };
  const auto in_frame = run(false), background = run(true), again = run(true);
  for (int frame = 0; frame < 8; ++frame) {
    EXPECT_EQ(in_frame[frame].palm_detector_ran, frame == 0 || frame == 3) << frame;
    EXPECT_EQ(background[frame].palm_detector_ran, frame == 0 || frame == 3) << frame;
    EXPECT_EQ(in_frame[frame].hands.size(), frame < 3 ? 1u : 2u) << frame;
    EXPECT_EQ(background[frame].hands.size(), frame < 5 ? 1u : 2u) << frame;
    ASSERT_EQ(again[frame].hands.size(), background[frame].hands.size()) << frame;
    for (std::size_t h = 0; h < background[frame].hands.size(); ++h)
      EXPECT_EQ(max_xy_diff(again[frame].hands[h], background[frame].hands[h]), 0) << frame;
  }
  // Once both are tracked, the two ways agree on where the hands are.
  ASSERT_EQ(background[7].hands.size(), 2u);
  for (const auto& h : background[7].hands) {
    double nearest = 1;
    for (const auto& g : in_frame[7].hands) nearest = std::min(nearest, max_xy_diff(h, g));
    EXPECT_LT(nearest, 0.01);
  }
}

TEST(HandsTracking, LandmarkRoiPointsFromTheWristThroughTheKnuckles) {
  // An upright synthetic hand in a square image: wrist at the bottom, MCPs above it.
  std::array<Eigen::Vector3d, kHandLandmarks> lm;
  for (int i = 0; i < kHandLandmarks; ++i) {
    const int finger = i == 0 ? 0 : (i - 1) / 4, joint = i == 0 ? 0 : (i - 1) % 4;
    lm[i] = {0.4 + 0.05 * finger, 0.6 - 0.05 * (joint + 1), 0};
  }
  lm[0] = {0.5, 0.7, 0};
  for (int f : {5, 9, 13}) lm[f].y() = 0.5;  // MCPs level, so the axis is vertical when centred
  lm[9].x() = 0.5, lm[5].x() = 0.45, lm[13].x() = 0.55;
  const auto upright = landmarks_to_roi(lm, 400, 400);
  EXPECT_NEAR(upright.rotation, 0, 1e-9);
  EXPECT_NEAR(upright.width, upright.height, 1e-12);  // square_long on a square image
  // The same hand turned a quarter turn (fingers pointing left on screen): rotation -pi/2.
  std::array<Eigen::Vector3d, kHandLandmarks> turned;
  for (int i = 0; i < kHandLandmarks; ++i) turned[i] = {0.5 + (lm[i].y() - 0.5), 0.5 - (lm[i].x() - 0.5), 0};
  const auto r = landmarks_to_roi(turned, 400, 400);
  EXPECT_NEAR(std::abs(r.rotation), std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(r.width, upright.width, 1e-9);
  // Scale 2.0 of the rotated extent of the 12 palm landmarks, shifted -0.1 towards the fingers.
  const double extent_y = 0.7 - 0.45;  // wrist 0.7 to the highest partial landmark (PIP, 0.45)
  EXPECT_NEAR(upright.height, 2.0 * std::max(extent_y, 0.25), 1e-9);
}

TEST(HandsTracking, RectTransformShiftsAlongTheRotatedAxis) {
  NormalizedRect r{0.5, 0.5, 0.2, 0.1, std::numbers::pi / 2};
  const auto t = transform_rect(r, 100, 100, 2.0, 0.0, -0.5);
  // Rotated a quarter turn, "up" in the rect's frame is +x on screen: shift_y -0.5 of h.
  EXPECT_NEAR(t.x_center, 0.5 + 0.5 * 0.1, 1e-12);
  EXPECT_NEAR(t.y_center, 0.5, 1e-12);
  EXPECT_NEAR(t.width, 0.4, 1e-12);  // long side 0.2 * 2
  EXPECT_NEAR(t.height, 0.4, 1e-12);
  EXPECT_NEAR(normalize_radians(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace mimic::hands
