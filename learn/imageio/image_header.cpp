#include "learn/imageio/image_header.hpp"

#include <algorithm>
#include <fstream>

#include "core/error.hpp"

namespace mimic::hands {
namespace {

std::uint32_t big_endian(const unsigned char* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

// JPEG: markers after the start of image (FF D8), each FF xx then (most) a 2-byte length that
// counts itself; the size is in the first start-of-frame segment (C0..CF but C4, C8 and CC:
// precision, height, width). Scanning stops at the start of scan: no size by then is an error.
bool jpeg_size(std::ifstream& in, int& width, int& height) {
  unsigned char b[8];
  for (int segments = 0; segments < 4096; ++segments) {
    int c = in.get();
    if (c != 0xFF) return false;
    while (c == 0xFF) c = in.get();  // fill bytes
    if (c == EOF) return false;
    const int marker = c;
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (marker == 0xD9 || marker == 0xDA) return false;                   // end of image, start of scan
    if (!in.read(reinterpret_cast<char*>(b), 2)) return false;
    const std::uint32_t length = big_endian(b, 2);
    if (length < 2) return false;
    const bool start_of_frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) {
      if (length < 7 || !in.read(reinterpret_cast<char*>(b), 5)) return false;
      height = static_cast<int>(big_endian(b + 1, 2));
      width = static_cast<int>(big_endian(b + 3, 2));
      return true;
    }
    in.seekg(static_cast<std::streamoff>(length - 2), std::ios::cur);
    if (!in) return false;
  }
  return false;
}

}  // namespace

ImageHeader read_image_header(const std::string& path, const std::string& field) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(field, "cannot be read");
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::streamsize got = in.gcount();
  ImageHeader h;
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (got >= 8 && std::equal(kPng, kPng + 8, head)) {
    // The first chunk is IHDR (13 bytes): width and height, 4 bytes each, big-endian.
    if (got < 24 || big_endian(head + 8, 4) != 13 || std::string(reinterpret_cast<char*>(head + 12), 4) != "IHDR")
      throw InputError(field, "is a PNG file without its IHDR header");
    const std::uint32_t w = big_endian(head + 16, 4), h32 = big_endian(head + 20, 4);
    if (w == 0 || h32 == 0 || w > 0x7FFFFFFF || h32 > 0x7FFFFFFF) throw InputError(field, "is a PNG file of no usable size");
    h.format = ImageHeader::Format::png;
    h.width = static_cast<int>(w), h.height = static_cast<int>(h32);
    return h;
  }
  if (got >= 3 && head[0] == 0xFF && head[1] == 0xD8 && head[2] == 0xFF) {
    in.clear();
    in.seekg(2);
    if (!jpeg_size(in, h.width, h.height) || h.width == 0 || h.height == 0)
      throw InputError(field, "is a JPEG file whose header gives no image size");
    h.format = ImageHeader::Format::jpeg;
    return h;
  }
  throw InputError(field, "is not a PNG or JPEG image");
}

ImageHeader check_image_size(const std::string& path, const std::string& field, std::optional<std::pair<int, int>> expected,
                             const ImageSizeCap& cap) {
  const ImageHeader h = read_image_header(path, field);
  const std::string size = std::to_string(h.width) + "x" + std::to_string(h.height);
  if (h.width > cap.max_side || h.height > cap.max_side ||
      static_cast<std::uint64_t>(h.width) * static_cast<std::uint64_t>(h.height) > cap.max_pixels)
    throw InputError(field, "declares " + size + " pixels, more than a frame may have (" + std::to_string(cap.max_pixels) +
                                " pixels, " + std::to_string(cap.max_side) + " a side); it was not decoded");
  if (expected && !(h.width == expected->first && h.height == expected->second) &&
      !(h.width == expected->second && h.height == expected->first))
    throw InputError(field, "declares " + size + " pixels but the recording's frames are " + std::to_string(expected->first) + "x" +
                                std::to_string(expected->second) + "; it was not decoded");
  return h;
}

}  // namespace mimic::hands
