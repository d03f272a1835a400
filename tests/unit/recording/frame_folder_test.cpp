// Folder-of-frames recordings hold each frame to its declared size before decoding it (issue 35,
// finding 3: a 2 MB PNG declaring 32768 x 32768 pixels was decoded, 3 GB, before its size was
// checked). The frames here are bare PNG headers: a decoder reached would fail on them otherwise.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/error.hpp"
#include "learn/recording/recording.hpp"

namespace mimic::recording {
namespace {

namespace fs = std::filesystem;

std::string png_header(std::uint32_t width, std::uint32_t height) {
  std::string h = "\x89PNG\r\n\x1a\n";
  const auto be = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) h += static_cast<char>((v >> s) & 0xFF);
  };
  be(13);
  h += "IHDR";
  be(width);
  be(height);
  h += std::string("\x08\x02\x00\x00\x00", 5);
  be(0);  // CRC: never read, the size is refused first
  return h;
}

std::string refusal_for(const std::string& color) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("mimic-folder-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "color");
  fs::create_directories(dir / "depth");
  std::ofstream(dir / "intrinsic.json")
      << R"({"width": 16, "height": 12, "intrinsic_matrix": [15, 0, 0, 0, 15, 0, 8, 6, 1], "depth_scale": 1000, "fps": 30})";
  std::ofstream(dir / "color" / "000000.png", std::ios::binary) << color;
  std::ofstream(dir / "depth" / "000000.png", std::ios::binary) << png_header(16, 12);
  std::string why;
  try {
    auto source = open_frame_folder(dir.string());
    RgbdFrame frame;
    source->next(frame);
  } catch (const InputError& e) {
    why = e.what();
  }
  fs::remove_all(dir);
  return why;
}

TEST(FrameFolder, AFramePastTheAbsoluteCapIsRefusedUndecoded) {
  const std::string why = refusal_for(png_header(32768, 32768));
  EXPECT_NE(why.find("color frame 000000.png declares 32768x32768 pixels, more than a frame may have"), std::string::npos) << why;
  EXPECT_NE(why.find("it was not decoded"), std::string::npos);
}

TEST(FrameFolder, AFrameOfAnotherSizeThanTheIntrinsicsIsRefusedUndecoded) {
  const std::string why = refusal_for(png_header(1920, 1080));
  EXPECT_NE(why.find("declares 1920x1080 pixels but the recording's frames are 16x12"), std::string::npos) << why;
}

TEST(FrameFolder, AFrameThatIsNeitherPngNorJpegIsRefused) {
  const std::string why = refusal_for("II*\0 a TIFF file named .png");
  EXPECT_NE(why.find("is not a PNG or JPEG image"), std::string::npos) << why;
}

}  // namespace
}  // namespace mimic::recording
