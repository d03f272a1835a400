// Fuzzes the metadata of a folder-of-frames recording: mimic.json, Open3D's intrinsic.json and
// TUM's rgb.txt/depth.txt, around one valid frame. Input: a layout byte, then the files'
// contents separated by NUL bytes. The only way out allowed is InputError.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "learn/recording/recording.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace fs = std::filesystem;

namespace {

// The folder with 16x12 colour and depth frames in both layouts' places (two Open3D, one TUM).
const fs::path& recording_folder() {
  static const fs::path root = [] {
    const fs::path r = mimic::fuzz::scratch() / "recording";
    for (const char* d : {"color", "depth", "rgb", "depth_tum"}) fs::create_directories(r / d);
    const cv::Mat color(12, 16, CV_8UC3, cv::Scalar(40, 120, 200));
    const cv::Mat depth(12, 16, CV_16UC1, cv::Scalar(800));
    for (const char* frame : {"000000.png", "000001.png"}) {
      cv::imwrite((r / "color" / frame).string(), color);
      cv::imwrite((r / "depth" / frame).string(), depth);
    }
    cv::imwrite((r / "rgb/1.0.png").string(), color);
    cv::imwrite((r / "depth_tum/1.0.png").string(), depth);
    return r;
  }();
  return root;
}

std::vector<std::string> split_nul(const std::uint8_t* data, std::size_t size, std::size_t parts) {
  std::vector<std::string> out(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0 && out.size() < parts) out.emplace_back();
    else out.back() += static_cast<char>(data[i]);
  }
  out.resize(parts);
  return out;
}

void put(const fs::path& p, const std::string& text, bool present) {
  std::error_code ec;
  fs::remove(p, ec);
  if (present) mimic::fuzz::write_file(p, text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mimic;
  if (size == 0) return 0;
  const fs::path& root = recording_folder();
  const bool tum = data[0] & 1;
  const auto files = split_nul(data + 1, size - 1, 3);
  // Open3D: intrinsic.json, mimic.json; TUM: rgb.txt, depth.txt, mimic.json. An empty part is
  // an absent file (except the TUM lists, which select the layout).
  put(root / "intrinsic.json", files[0], !tum && !files[0].empty());
  put(root / "rgb.txt", files[0], tum);
  put(root / "depth.txt", files[1], tum);
  put(root / "mimic.json", tum ? files[2] : files[1], !(tum ? files[2] : files[1]).empty());
  try {
    auto source = recording::open_frame_folder(root.string());
    recording::RgbdFrame frame;
    for (int i = 0; i < 3 && source->next(frame); ++i) {
    }
  } catch (const InputError& e) {
    fuzz::expected(e);
  }
  return 0;
}
