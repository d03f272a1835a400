// Fuzzes the RealSense .bag reader (rosbag v2 records, connection headers, camera_info, the
// depth-units option, extrinsics and image messages parsed from their raw bytes). Two inputs in
// three have their uncompressed chunks compressed first (bz2 or lz4, chosen by the input's size,
// tests/support/bag_chunks.hpp): mutations of a plain bag's messages then reach the reader inside
// compressed chunks, where a lying message length once crashed mimicd (docs/reliability.md). The
// only way out allowed is InputError.
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "learn/recording/realsense_bag.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tests/support/bag_chunks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mimic;
  const auto bag = mimic::fuzz::scratch() / "recording.bag";
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::optional<std::string> packed;
  if (size % 3 != 0)
    packed = test::compress_chunks(input, size % 3 == 1 ? test::ChunkCompression::bz2 : test::ChunkCompression::lz4);
  if (packed) fuzz::write_file(bag, *packed);
  else fuzz::write_file(bag, data, size);
  try {
    if (!recording::looks_like_bag(bag.string())) return 0;
    // A small chunk limit: rosbag_storage allocates each chunk whole, and slow inputs starve the fuzzer.
    auto source = recording::open_realsense_bag(bag.string(), {.max_chunk_bytes = 4 << 20});
    recording::RgbdFrame frame;
    for (int i = 0; i < 3 && source->next(frame); ++i) {
    }
  } catch (const InputError& e) {
    fuzz::expected(e);
  }
  return 0;
}
