#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "learn/features/hand/depth_lookup.hpp"

using namespace mimic;

namespace {
struct Image {
  int w = 40, h = 30;
  std::vector<std::uint16_t> px = std::vector<std::uint16_t>(40 * 30, 0);
  DepthImageView view() const { return {px.data(), w, h, static_cast<std::size_t>(w), 0.001}; }
  void set(int x, int y, std::uint16_t v) { px[static_cast<std::size_t>(y * w + x)] = v; }
  void fill(int x0, int y0, int x1, int y1, std::uint16_t v) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, v);
  }
};
}  // namespace

TEST(DepthLookup, MedianIgnoresZeros) {
  Image img;
  img.fill(8, 8, 12, 12, 800);  // 5 x 5 window around (10, 10)
  img.set(10, 10, 0);           // a hole right at the keypoint
  img.set(9, 9, 2000);          // an outlier
  const auto d = robust_depth(img.view(), 10.5, 10.5);
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(*d, 0.8);
}

TEST(DepthLookup, GrowsTheWindowWhenTooFewAreValid) {
  Image img;
  // Only the ring at distance 4 has data: the 5x5 and 7x7 windows are empty, 9x9 finds it.
  for (int i = -4; i <= 4; ++i) {
    img.set(20 + i, 11, 900);
    img.set(20 + i, 19, 900);
    img.set(16, 15 + i, 900);
    img.set(24, 15 + i, 900);
  }
  const auto d = robust_depth(img.view(), 20.2, 15.7);
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(*d, 0.9);
  DepthLookupOptions small;
  small.max_window = 7;
  EXPECT_FALSE(robust_depth(img.view(), 20.2, 15.7, small));
}

TEST(DepthLookup, UnknownWhenNothingValidOrOutside) {
  Image img;
  EXPECT_FALSE(robust_depth(img.view(), 10, 10));
  img.fill(0, 0, 39, 29, 500);
  EXPECT_FALSE(robust_depth(img.view(), -1, 10));
  EXPECT_FALSE(robust_depth(img.view(), 10, 30));
  EXPECT_FALSE(robust_depth(img.view(), std::nan(""), 3));
  EXPECT_TRUE(robust_depth(img.view(), 0, 0));  // corner: window clipped to the image
}

TEST(DepthLookup, MinimumShareIsEnforced) {
  Image img;
  img.set(10, 10, 700);  // 1 of 25 valid: below 25 % in every window up to 13x13
  EXPECT_FALSE(robust_depth(img.view(), 10, 10));
  DepthLookupOptions lax;
  lax.min_valid_share = 0.0;
  EXPECT_DOUBLE_EQ(*robust_depth(img.view(), 10, 10, lax), 0.7);
}

TEST(DepthLookup, LowPercentilePrefersTheNearCluster) {
  Image img;
  img.fill(8, 8, 12, 12, 1000);  // background
  img.fill(8, 8, 12, 10, 600);   // the fingertip covers 15 of 25 pixels
  img.fill(8, 11, 12, 12, 1000);
  DepthLookupOptions near;
  near.percentile = 0.1;
  EXPECT_DOUBLE_EQ(*robust_depth(img.view(), 10, 10, near), 0.6);
  img.fill(8, 8, 12, 9, 1000);  // now only 5 of 25 are hand: the median is background
  EXPECT_DOUBLE_EQ(*robust_depth(img.view(), 10, 10), 1.0);
  EXPECT_DOUBLE_EQ(*robust_depth(img.view(), 10, 10, near), 0.6);
}
