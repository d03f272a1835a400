#pragma once
// 8-bit RGB images as plain values: RgbImage owns its pixels, RgbView looks at any (row-major, 3
// bytes per pixel, `stride` bytes per row). The hands pipeline reads pixels only through a view,
// and recordings hand frames over as RgbImage, so neither depends on OpenCV (image_file.hpp
// does: it reads and writes files).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mimic::hands {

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

}  // namespace mimic::hands
