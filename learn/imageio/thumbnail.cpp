#include "learn/imageio/thumbnail.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "learn/imageio/image_file.hpp"

namespace mimic::hands {
namespace {

// A view over the image's own bytes (RGB order, as OpenCV's functions here do not care).
cv::Mat wrap(RgbImage& image) { return cv::Mat(image.height, image.width, CV_8UC3, image.pixels.data()); }

RgbImage copy_of(const cv::Mat& rgb) {
  RgbImage out;
  out.width = rgb.cols, out.height = rgb.rows;
  out.pixels.resize(static_cast<std::size_t>(rgb.cols) * rgb.rows * 3);
  for (int y = 0; y < rgb.rows; ++y)
    std::memcpy(out.pixels.data() + static_cast<std::size_t>(y) * rgb.cols * 3, rgb.ptr(y), static_cast<std::size_t>(rgb.cols) * 3);
  return out;
}

}  // namespace

RgbImage scaled_to_width(const RgbImage& image, int width) {
  if (width >= image.width || width <= 0) return image;
  const int height = std::max(1, static_cast<int>(std::lround(static_cast<double>(image.height) * width / image.width)));
  RgbImage source = image;
  cv::Mat out;
  cv::resize(wrap(source), out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return copy_of(out);
}

std::string encode_jpeg(const RgbImage& image, int quality) {
  RgbImage source = image;
  cv::Mat bgr;
  cv::cvtColor(wrap(source), bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, std::clamp(quality, 1, 100)});
  } catch (const cv::Exception&) {
  }
  if (!ok) throw InputError("image", "cannot encode the frame as JPEG");
  return std::string(bytes.begin(), bytes.end());
}

RgbImage decode_image(const std::string& bytes) {
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
  }
  if (bgr.empty()) throw InputError("image", "cannot decode the image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return copy_of(rgb);
}

void draw_hand(RgbImage& image, const std::array<Eigen::Vector2d, 21>& pixels, bool filled_in) {
  cv::Mat rgb = wrap(image);
  const int thickness = std::max(1, std::min(image.width, image.height) / 160);
  // OpenCV's drawing takes integer pixels; 4 fractional bits keep sub-pixel placement.
  constexpr int kShift = 4;
  const auto px = [&](int i) {
    // The landmark's pixel centre convention is i + 0.5 (core/geometry/camera.hpp): OpenCV's is i.
    return cv::Point(static_cast<int>(std::lround((pixels[i].x() - 0.5) * (1 << kShift))),
                     static_cast<int>(std::lround((pixels[i].y() - 0.5) * (1 << kShift))));
  };
  const cv::Scalar bone = filled_in ? cv::Scalar(170, 170, 170) : cv::Scalar(40, 220, 90);
  const cv::Scalar joint = filled_in ? cv::Scalar(200, 200, 200) : cv::Scalar(230, 40, 40);
  for (const auto& b : kHandConnections) cv::line(rgb, px(b[0]), px(b[1]), bone, thickness, cv::LINE_AA, kShift);
  for (int i = 0; i < 21; ++i)
    cv::circle(rgb, px(i), (thickness + 1) << kShift, joint, filled_in ? thickness : cv::FILLED, cv::LINE_AA, kShift);
}

void draw_caption(RgbImage& image, const std::string& text) {
  cv::Mat rgb = wrap(image);
  const double scale = std::max(0.3, image.width / 900.0);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const int pad = std::max(2, size.height / 3);
  cv::rectangle(rgb, cv::Rect(0, 0, std::min(image.width, size.width + 2 * pad), size.height + baseline + 2 * pad),
                cv::Scalar(20, 20, 20), cv::FILLED);
  cv::putText(rgb, text, cv::Point(pad, pad + size.height), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
}

}  // namespace mimic::hands
