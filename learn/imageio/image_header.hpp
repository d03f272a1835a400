#pragma once
// The size an image file declares, read from its header before a decoder allocates anything: a
// 2 MB PNG may declare 32768 x 32768 pixels (3 GB decoded), so a reader of untrusted frames
// checks the declared size first (docs/reliability.md#hostile-input). Only PNG and JPEG are
// recognised: OpenCV picks its decoder from the bytes, not the name, so a frame named .png that
// is a TIFF or an OpenEXR file would reach those decoders; here it is refused.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace mimic::hands {

struct ImageHeader {
  enum class Format { png, jpeg } format = Format::png;
  int width = 0, height = 0;
};

// The format and size `path` declares (PNG: its IHDR; JPEG: its first start-of-frame marker).
// Throws InputError(field, ...) for any other format or a header that cannot be read.
ImageHeader read_image_header(const std::string& path, const std::string& field);

// Sizes past these are refused whatever a recording says of itself: 16.7 megapixels (the largest
// RGB-D colour streams are 12 MP, Azure Kinect's 4096 x 3072), 8192 pixels a side.
struct ImageSizeCap {
  int max_side = 8192;
  std::uint64_t max_pixels = 4096ull * 4096;
};

// read_image_header, then the declared size held to `cap` and, when given, to `expected` (either
// way round: EXIF orientation may turn the decoded image). Throws InputError(field, ...) naming
// the sizes.
ImageHeader check_image_size(const std::string& path, const std::string& field,
                             std::optional<std::pair<int, int>> expected, const ImageSizeCap& cap = {});

}  // namespace mimic::hands
