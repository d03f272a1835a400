#pragma once
// Images as plain values. RgbImage (8-bit RGB) owns its pixels, RgbView looks at any (row-major, 3
// bytes per pixel, `stride` bytes per row); DepthImage (16-bit depth units, aligned to colour)
// and DepthImageView likewise. The hands pipeline reads pixels only through a view, and
// recordings hand frames over as images, so neither depends on OpenCV (only
// learn/imageio/image_file.hpp does: it reads and writes image files).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mimic {

struct RgbView {
  const std::uint8_t* data = nullptr;
  int width = 0, height = 0;
  std::size_t stride = 0;  // bytes per row
  const std::uint8_t* pixel(int x, int y) const { return data + static_cast<std::size_t>(y) * stride + 3 * static_cast<std::size_t>(x); }
};

struct RgbImage {
  std::vector<std::uint8_t> pixels;  // width * height * 3, RGB
  int width = 0, height = 0;
  RgbView view() const { return {pixels.data(), width, height, static_cast<std::size_t>(width) * 3}; }
};

struct DepthImageView {
  const std::uint16_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::size_t stride = 0;          // elements per row
  double metres_per_unit = 0.001;  // RealSense default; TUM: 1 / 5000
  std::uint16_t at(int x, int y) const { return data[static_cast<std::size_t>(y) * stride + x]; }
};

struct DepthImage {
  std::vector<std::uint16_t> data;
  int width = 0, height = 0;
  DepthImageView view(double metres_per_unit) const {
    return {data.data(), width, height, static_cast<std::size_t>(width), metres_per_unit};
  }
};

}  // namespace mimic
