// Pairing colour with depth frames: half the slower stream's period, the nearest frame.
#include <gtest/gtest.h>

#include "learn/recording/frame_pairing.hpp"

using namespace mimic::recording;

TEST(FramePairing, ToleranceIsHalfTheSlowerPeriod) {
  EXPECT_DOUBLE_EQ(pairing_tolerance(1.0 / 30, 1.0 / 6), 1.0 / 12);
  EXPECT_DOUBLE_EQ(pairing_tolerance(std::nullopt, std::nullopt), 0.020);
  const std::vector<double> stamps = {0, 0.1, 0.2, 0.35, 0.4};
  EXPECT_DOUBLE_EQ(*median_period(stamps), 0.1);
  EXPECT_FALSE(median_period(std::vector<double>{1.0}));
}

TEST(FramePairing, SixFramesASecondFiftyFourMillisecondsApartPair) {
  std::vector<double> color, depth;
  for (int k = 0; k < 12; ++k) color.push_back(k / 6.0), depth.push_back(k / 6.0 + 0.054);
  const Pairing p = pair_frames(color, depth, pairing_tolerance(1 / 6.0, 1 / 6.0));
  EXPECT_EQ(p.paired, 12u);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(p.depth_of[k], static_cast<std::size_t>(k));
  EXPECT_NEAR(p.nearest_gap, 0.054, 1e-12);
  // With the old fixed 20 ms nothing paired.
  EXPECT_EQ(pair_frames(color, depth, 0.020).paired, 0u);
}

TEST(FramePairing, TheMessageSaysWhatWasFound) {
  EXPECT_EQ(no_pairs_message(12, 10, 1 / 12.0, 0.102),
            "no colour frame has a depth frame within 83 ms (12 colour, 10 depth frames; the nearest pair is 102 ms apart)");
  EXPECT_EQ(no_pairs_message(3, 0, 0.02, -1), "no colour frame has a depth frame (3 colour, 0 depth frames)");
}
