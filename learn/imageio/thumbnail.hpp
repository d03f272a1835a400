#pragma once
// Small JPEG frames for people to look at (the web face's filmstrip): scaling, JPEG both ways,
// and a hand skeleton drawn at given pixels. OpenCV stays behind this header.
#include <array>
#include <string>

#include <Eigen/Core>

#include "core/image.hpp"

namespace mimic::hands {

// `image` scaled (area-averaged) to `width` pixels wide, its aspect kept; returned as is when it
// is no wider.
RgbImage scaled_to_width(const RgbImage& image, int width);
// JPEG bytes (quality 1..100). Throws InputError("image", ...) when OpenCV cannot encode.
std::string encode_jpeg(const RgbImage& image, int quality);
// Any image OpenCV decodes, as RGB. Throws InputError("image", ...).
RgbImage decode_image(const std::string& bytes);
// The 21 landmarks at `pixels` with the skeleton's bones; `filled_in` (a sample interpolated
// across a gap, not observed) draws them hollow and grey.
void draw_hand(RgbImage& image, const std::array<Eigen::Vector2d, 21>& pixels, bool filled_in);
// One line of text (ASCII) at the top left, on a dark band so it reads on any frame.
void draw_caption(RgbImage& image, const std::string& text);

}  // namespace mimic::hands
