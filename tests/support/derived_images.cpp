#include "tests/support/derived_images.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mimic::test {
namespace {


RgbImage blank(int w, int h, std::uint8_t value) {
  RgbImage out;
  out.width = w, out.height = h;
  out.pixels.assign(static_cast<std::size_t>(w) * h * 3, value);
  return out;
}

std::uint8_t* at(RgbImage& im, int x, int y) { return im.pixels.data() + (static_cast<std::size_t>(y) * im.width + x) * 3; }
const std::uint8_t* at(const RgbImage& im, int x, int y) {
  return im.pixels.data() + (static_cast<std::size_t>(y) * im.width + x) * 3;
}

// Rotates by `degrees` (counter-clockwise on screen) about the centre into a canvas that holds
// the whole image; bilinear, uncovered pixels mid-gray.
RgbImage rotate(const RgbImage& src, double degrees) {
  const double a = degrees * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
  const int w = static_cast<int>(std::ceil(std::abs(src.width * c) + std::abs(src.height * s)));
  const int h = static_cast<int>(std::ceil(std::abs(src.width * s) + std::abs(src.height * c)));
  RgbImage out = blank(w, h, 128);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - w / 2.0, dy = y + 0.5 - h / 2.0;
      // Inverse map (y down: a counter-clockwise turn on screen).
      const double sx = c * dx - s * dy + src.width / 2.0 - 0.5, sy = s * dx + c * dy + src.height / 2.0 - 0.5;
      if (sx < 0 || sy < 0 || sx > src.width - 1 || sy > src.height - 1) continue;
      const int x0 = static_cast<int>(sx), y0 = static_cast<int>(sy);
      const int x1 = std::min(x0 + 1, src.width - 1), y1 = std::min(y0 + 1, src.height - 1);
      const double fx = sx - x0, fy = sy - y0;
      for (int ch = 0; ch < 3; ++ch) {
        const double v = (at(src, x0, y0)[ch] * (1 - fx) + at(src, x1, y0)[ch] * fx) * (1 - fy) +
                         (at(src, x0, y1)[ch] * (1 - fx) + at(src, x1, y1)[ch] * fx) * fy;
        at(out, x, y)[ch] = static_cast<std::uint8_t>(std::lround(v));
      }
    }
  }
  return out;
}

// Exact quarter turn clockwise.
RgbImage rotate90(const RgbImage& src) {
  RgbImage out = blank(src.height, src.width, 0);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) std::copy_n(at(src, x, y), 3, at(out, src.height - 1 - y, x));
  return out;
}

// Resize by area averaging (down) or bilinear with half-pixel centres (up).
RgbImage scale(const RgbImage& src, double factor) {
  const int w = static_cast<int>(std::lround(src.width * factor)), h = static_cast<int>(std::lround(src.height * factor));
  RgbImage out = blank(w, h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double sx = std::clamp((x + 0.5) / factor - 0.5, 0.0, src.width - 1.0);
      const double sy = std::clamp((y + 0.5) / factor - 0.5, 0.0, src.height - 1.0);
      double acc[3] = {0, 0, 0};
      if (factor < 1) {
        const int r = static_cast<int>(std::floor(0.5 / factor));  // box of about 1/factor pixels
        int n = 0;
        for (int yy = std::max(0, static_cast<int>(sy) - r + 1); yy <= std::min(src.height - 1, static_cast<int>(sy) + r); ++yy)
          for (int xx = std::max(0, static_cast<int>(sx) - r + 1); xx <= std::min(src.width - 1, static_cast<int>(sx) + r); ++xx, ++n)
            for (int ch = 0; ch < 3; ++ch) acc[ch] += at(src, xx, yy)[ch];
        for (double& v : acc) v /= std::max(n, 1);
      } else {
        const int x0 = static_cast<int>(sx), y0 = static_cast<int>(sy);
        const int x1 = std::min(x0 + 1, src.width - 1), y1 = std::min(y0 + 1, src.height - 1);
        const double fx = sx - x0, fy = sy - y0;
        for (int ch = 0; ch < 3; ++ch)
          acc[ch] = (at(src, x0, y0)[ch] * (1 - fx) + at(src, x1, y0)[ch] * fx) * (1 - fy) +
                    (at(src, x0, y1)[ch] * (1 - fx) + at(src, x1, y1)[ch] * fx) * fy;
      }
      for (int ch = 0; ch < 3; ++ch) at(out, x, y)[ch] = static_cast<std::uint8_t>(std::lround(acc[ch]));
    }
  }
  return out;
}

// `src` pasted at (x, y) into a canvas.
void paste(RgbImage& canvas, const RgbImage& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x)
      if (x0 + x >= 0 && x0 + x < canvas.width && y0 + y >= 0 && y0 + y < canvas.height)
        std::copy_n(at(src, x, y), 3, at(canvas, x0 + x, y0 + y));
}

RgbImage mirror(const RgbImage& src) {
  RgbImage out = src;
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) std::copy_n(at(src, src.width - 1 - x, y), 3, at(out, x, y));
  return out;
}

// The w x h window of `src` at (x, y), inside the image.
RgbImage crop(const RgbImage& src, int x0, int y0, int w, int h) {
  RgbImage out = blank(w, h, 0);
  for (int y = 0; y < h; ++y) std::copy_n(at(src, x0, y0 + y), 3 * w, at(out, 0, y));
  return out;
}

}  // namespace

std::vector<DerivedImage> derived_hand_images(const std::string& dir) {
  const auto thumbs = hands::read_image(dir + "/thumbs_up.jpg");
  const auto pointing = hands::read_image(dir + "/pointing_up.jpg");
  const auto victory = hands::read_image(dir + "/victory.jpg");
  std::vector<DerivedImage> out;
  out.push_back({"thumbs_up_rot90.png", rotate90(thumbs)});
  out.push_back({"pointing_up_rot30.png", rotate(pointing, 30)});
  out.push_back({"victory_rot-45.png", rotate(victory, -45)});
  out.push_back({"thumbs_up_rot135.png", rotate(thumbs, 135)});
  out.push_back({"pointing_up_x0.6.png", scale(pointing, 0.6)});  // the official runtime finds no hand here
  out.push_back({"pointing_up_x0.8.png", scale(pointing, 0.8)});
  out.push_back({"victory_x1.7.png", scale(victory, 1.7)});
  RgbImage landscape = blank(640, 480, 40);
  paste(landscape, thumbs, 200, 30);
  out.push_back({"thumbs_up_landscape.png", std::move(landscape)});
  RgbImage portrait = blank(420, 640, 200);
  paste(portrait, victory, 0, 110);
  out.push_back({"victory_portrait.png", std::move(portrait)});
  // A right and a left hand: the thumbs-up hand beside its mirror image.
  const RgbImage hand = crop(thumbs, 150, 0, 270, 420);
  RgbImage two = blank(2 * hand.width, hand.height, 0);
  paste(two, hand, 0, 0);
  paste(two, mirror(hand), hand.width, 0);
  out.push_back({"two_hands.png", std::move(two)});
  return out;
}

}  // namespace mimic::test
