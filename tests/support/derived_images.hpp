#pragma once
// Images derived from the shared hand photos for the accuracy tests: rotations, scalings, a
// letterboxed landscape and two hands in one frame. Deterministic (our own resampling, rounded
// once), so the stored oracle output (tests/data/hands/) stays valid for them.
#include <string>
#include <vector>

#include "learn/imageio/image_file.hpp"

namespace mimic::test {

struct DerivedImage {
  std::string name;  // file name the oracle saw, e.g. "victory_rot30.png"
  RgbImage image;
};

// `source_dir`: the folder of thumbs_up.jpg, pointing_up.jpg and victory.jpg.
std::vector<DerivedImage> derived_hand_images(const std::string& source_dir);

}  // namespace mimic::test
