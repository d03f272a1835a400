#include "learn/hands/image_to_tensor.hpp"

#include <algorithm>
#include <cmath>

namespace mimic::hands {

void image_to_tensor(const RgbView& image, const PixelRect& rect, int out_w, int out_h, Border border, float* out) {
  const double c = std::cos(rect.rotation), s = std::sin(rect.rotation);
  const double w = image.width, h = image.height;
  constexpr double kScale = 1.0 / 255.0;
  for (int j = 0; j < out_h; ++j) {
    const double v = (j + 0.5) / out_h - 0.5;
    for (int i = 0; i < out_w; ++i, out += 3) {
      const double u = (i + 0.5) / out_w - 0.5;
      const double sx = rect.cx + u * rect.width * c - v * rect.height * s;
      const double sy = rect.cy + u * rect.width * s + v * rect.height * c;
      if (border == Border::zero && (sx < 0 || sx > w || sy < 0 || sy > h)) {
        out[0] = out[1] = out[2] = 0.0f;
        continue;
      }
      // Clamp-to-edge is the same as clamping the sample point to the outer pixel centres.
      const double px = std::clamp(sx - 0.5, 0.0, w - 1), py = std::clamp(sy - 0.5, 0.0, h - 1);
      const int x0 = static_cast<int>(px), y0 = static_cast<int>(py);
      const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
      const double fx = px - x0, fy = py - y0;
      const auto* p00 = image.pixel(x0, y0);
      const auto* p01 = image.pixel(x1, y0);
      const auto* p10 = image.pixel(x0, y1);
      const auto* p11 = image.pixel(x1, y1);
      for (int ch = 0; ch < 3; ++ch) {
        const double top = p00[ch] * (1 - fx) + p01[ch] * fx;
        const double bottom = p10[ch] * (1 - fx) + p11[ch] * fx;
        out[ch] = static_cast<float>((top * (1 - fy) + bottom * fy) * kScale);
      }
    }
  }
}

Letterbox letterbox(double width, double height, int tensor_w, int tensor_h) {
  const double tensor_aspect = static_cast<double>(tensor_h) / tensor_w;
  const double roi_aspect = height / width;
  if (tensor_aspect > roi_aspect) return {width, width * tensor_aspect, 0.0, (1 - roi_aspect / tensor_aspect) / 2};
  return {height / tensor_aspect, height, (1 - tensor_aspect / roi_aspect) / 2, 0.0};
}

}  // namespace mimic::hands
