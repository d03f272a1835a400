#pragma once
// ImageToTensorCalculator as MediaPipe's GPU/JS path does it: a rotated rectangle of the image
// resampled to a float tensor in [0, 1] with bilinear filtering in floating point.
//
// Output pixel (i, j) samples the source at u = (i+0.5)/out_w - 0.5, v = (j+0.5)/out_h - 0.5:
//   sx = cx + u w cos r - v h sin r,  sy = cy + u w sin r + v h cos r
// in continuous pixel coordinates (pixel k's centre at k + 0.5), clamped to the edge pixels;
// with zero borders, samples outside [0, W] x [0, H] are 0. No uint8 rounding of the result:
// OpenCV's fixed-point warps move the landmarks by up to 10 px against Google's runtime.
#include "core/image.hpp"

namespace mimic::hands {

enum class Border { zero, replicate };

struct PixelRect {  // a rotated rectangle in pixels
  double cx = 0, cy = 0, width = 0, height = 0, rotation = 0;
};

// Writes out_h x out_w x 3 floats (RGB, row-major) to `out`.
void image_to_tensor(const RgbView& image, const PixelRect& rect, int out_w, int out_h, Border border, float* out);

// Keep-aspect-ratio letterbox (PadRoi): the rect grown to the tensor's aspect ratio, and the
// normalized padding that adds on each side (left/right, top/bottom).
struct Letterbox {
  double width = 0, height = 0;
  double pad_x = 0, pad_y = 0;
};
Letterbox letterbox(double width, double height, int tensor_w, int tensor_h);

}  // namespace mimic::hands
