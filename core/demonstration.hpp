#pragma once
// Demonstration: what a skill is learned from, whatever the source (a HandTrack, a CSV of
// end-effector poses). Orientation is the end-effector (gripper) orientation; grip is 1 when the
// gripper should be closed, 0 when open.
#include <vector>

#include "core/geometry/types.hpp"

namespace mimic {

struct Demonstration {
  std::vector<double> t;
  std::vector<Vec3> position;
  std::vector<Quat> orientation;  // same length as t; identity when the source had none
  std::vector<double> grip;       // same length as t; 0 when the source had none
  std::size_t size() const { return t.size(); }
};

}  // namespace mimic
