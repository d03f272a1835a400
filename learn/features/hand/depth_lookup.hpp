#pragma once
// Robust depth at a keypoint (docs/hand-3d.md, "Votes"): zero means "no data" and is never
// averaged in. Take a percentile (the median by default) of the valid depths in a square window
// around the pixel; if too few are valid, grow the window; if none suffices, the depth is unknown.
#include <optional>

#include "core/image.hpp"

namespace mimic {

struct DepthLookupOptions {
  int initial_window = 5;         // odd
  int max_window = 13;            // odd
  double min_valid_share = 0.25;  // of the window's pixels inside the image
  // 0.5: median. Fingertips sit on depth edges; a low percentile prefers the nearer (hand) cluster.
  double percentile = 0.5;
};

// Depth in metres at pixel coordinates (x, y) (pixel i covers [i, i + 1)), or nullopt when unknown.
// Allocation-free.
std::optional<double> robust_depth(const DepthImageView& image, double x, double y,
                                   const DepthLookupOptions& options = {});

}  // namespace mimic
