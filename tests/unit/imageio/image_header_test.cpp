// Image sizes read from headers (learn/imageio/image_header.hpp): PNG's IHDR, JPEG's start of
// frame after segments of any length, and the refusals, on files written here byte by byte.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "core/error.hpp"
#include "learn/imageio/image_header.hpp"

namespace mimic::hands {
namespace {

std::string file_of(const std::string& bytes) {
  static int n = 0;
  const std::string path = ::testing::TempDir() + "/header-" + std::to_string(::getpid()) + "-" + std::to_string(n++);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string be16(unsigned v) { return {static_cast<char>(v >> 8), static_cast<char>(v & 0xFF)}; }

std::string png(unsigned width, unsigned height) {
  std::string h = "\x89PNG\r\n\x1a\n";
  h += std::string("\0\0\0\x0dIHDR", 8);
  for (unsigned v : {width, height}) h += be16(v >> 16) + be16(v & 0xFFFF);
  return h + std::string("\x08\x02\0\0\0\0\0\0\0", 9);
}

// SOI, an APP1 segment of `app_bytes`, a DQT, then SOF2 (progressive) with the size.
std::string jpeg(unsigned width, unsigned height, std::size_t app_bytes) {
  std::string j = "\xFF\xD8";
  j += "\xFF\xE1" + be16(static_cast<unsigned>(app_bytes + 2)) + std::string(app_bytes, 'e');
  j += "\xFF\xDB" + be16(3) + "q";
  j += "\xFF\xFF\xC2" + be16(11) + "\x08" + be16(height) + be16(width) + "\x01\x01\x11\x00";
  return j + "\xFF\xDA";
}

TEST(ImageHeader, ReadsPngAndJpegSizesWithoutDecoding) {
  const ImageHeader p = read_image_header(file_of(png(640, 480)), "frame");
  EXPECT_EQ(p.format, ImageHeader::Format::png);
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 480);
  const ImageHeader j = read_image_header(file_of(jpeg(1280, 720, 60000)), "frame");
  EXPECT_EQ(j.format, ImageHeader::Format::jpeg);
  EXPECT_EQ(j.width, 1280);
  EXPECT_EQ(j.height, 720);
}

TEST(ImageHeader, RefusesOtherFormatsAndHeadersWithoutASize) {
  for (const std::string& bad : {std::string("II*\0tiff"), std::string("BM bitmap"), std::string("\x89PNG\r\n\x1a\n", 8),
                                 std::string("\xFF\xD8\xFF\xDA"), std::string("\xFF\xD8") + "\xFF\xC0" + be16(11) + "\x08" + be16(0) + be16(5)}) {
    EXPECT_THROW(read_image_header(file_of(bad), "frame"), InputError) << bad;
  }
}

TEST(ImageHeader, HoldsTheSizeToTheCapAndToTheExpectedSizeEitherWayRound) {
  EXPECT_THROW(check_image_size(file_of(png(32768, 32768)), "frame", std::nullopt), InputError);
  EXPECT_THROW(check_image_size(file_of(png(9000, 10)), "frame", std::nullopt), InputError);  // a side past 8192
  EXPECT_NO_THROW(check_image_size(file_of(png(4096, 3072)), "frame", std::nullopt));
  EXPECT_NO_THROW(check_image_size(file_of(png(480, 640)), "frame", std::make_pair(640, 480)));  // EXIF may turn it
  try {
    check_image_size(file_of(jpeg(641, 480, 10)), "frame", std::make_pair(640, 480));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "frame");
    EXPECT_NE(std::string(e.what()).find("declares 641x480 pixels but the recording's frames are 640x480"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mimic::hands
