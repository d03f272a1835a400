#pragma once
// Trajectory demonstrations without video: CSV rows of t, x, y, z [, qw, qx, qy, qz] [, grip]
// (seconds, metres, a unit quaternion in (w, x, y, z) order, grip 1 closed / 0 open).
// An optional header names the columns (then in any order, quaternion all or none); without one
// the column count tells the layout (4, 5, 8 or 9). Lines starting with '#' and blank lines are
// skipped. Every error names the line (and column) at fault.
#include <istream>
#include <string_view>

#include "core/demonstration.hpp"

namespace mimic {

Demonstration read_demonstration_csv(std::istream& in);
Demonstration demonstration_from_csv(std::string_view text);

}  // namespace mimic
