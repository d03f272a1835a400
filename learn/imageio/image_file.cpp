#include "learn/imageio/image_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

#include <cstring>

#include "core/error.hpp"

namespace mimic::hands {

const int kHandConnections[21][2] = {{0, 1},   {1, 2},   {2, 3},   {3, 4},   {0, 5},   {5, 6},   {6, 7},
                                     {7, 8},   {5, 9},   {9, 10},  {10, 11}, {11, 12}, {9, 13},  {13, 14},
                                     {14, 15}, {15, 16}, {13, 17}, {0, 17},  {17, 18}, {18, 19}, {19, 20}};

RgbImage read_image(const std::string& path) {
  // OpenCV would also print its own warning to stderr; our error says it in one line.
  static const bool quiet = (cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR), true);
  (void)quiet;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError("image", path + ": no such file");
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
  }
  if (bgr.empty()) throw InputError("image", path + ": cannot read or decode the image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  RgbImage out;
  out.width = rgb.cols, out.height = rgb.rows;
  out.pixels.resize(static_cast<std::size_t>(rgb.cols) * rgb.rows * 3);
  for (int y = 0; y < rgb.rows; ++y)
    std::memcpy(out.pixels.data() + static_cast<std::size_t>(y) * rgb.cols * 3, rgb.ptr(y),
                static_cast<std::size_t>(rgb.cols) * 3);
  return out;
}

void write_overlay(const std::string& path, const RgbImage& image, const HandsResult& result) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const int thickness = std::max(1, std::min(image.width, image.height) / 200);
  for (const auto& h : result.hands) {
    const auto px = [&](int i) {
      return cv::Point(static_cast<int>(std::lround(h.image[i].x() * image.width)),
                       static_cast<int>(std::lround(h.image[i].y() * image.height)));
    };
    for (const auto& bone : kHandConnections) cv::line(bgr, px(bone[0]), px(bone[1]), {0, 255, 0}, thickness, cv::LINE_AA);
    for (int i = 0; i < kHandLandmarks; ++i) cv::circle(bgr, px(i), 2 * thickness + 1, {0, 0, 255}, cv::FILLED, cv::LINE_AA);
    cv::putText(bgr, h.anatomical + " hand", px(0) + cv::Point(5, 15), cv::FONT_HERSHEY_SIMPLEX, 0.4 * thickness,
                {255, 255, 255}, thickness, cv::LINE_AA);
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
  }
  if (!ok) throw InputError("overlay", path + ": cannot write the overlay image");
}

}  // namespace mimic::hands
