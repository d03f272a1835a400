#pragma once
// HandTrack: the hand of one demonstration, one sample per camera frame, in the robot base frame.
#include <string>
#include <vector>

#include "core/rotation.hpp"

namespace mimic {

struct HandSample {
  double t = 0;              // seconds since the first frame
  Vec3 wrist = Vec3::Zero();  // metres, base frame
  Quat hand = Quat::Identity();
  Quat gripper = Quat::Identity();  // gripper_from_hand(hand)
  EulerYpr euler;                   // of the hand (the paper's Fig. 3 a-c), unwrapped over time
  double thumb_index = 0;           // |thumb tip - index tip|, metres
  bool grasp = false;               // thumb_index below the grasp threshold
  bool valid = false;               // false: no hand or no depth in this frame (a gap)
  bool interpolated = false;        // true: filled in across a short gap
};

struct HandTrack {
  std::vector<HandSample> samples;
  std::string orientation_feature = "paper";  // "paper" or "palm": how `hand` was computed
  double grasp_threshold = 0.10;
  int filter_window = 1;  // mean-filter window already applied (1: raw features)
};

}  // namespace mimic
