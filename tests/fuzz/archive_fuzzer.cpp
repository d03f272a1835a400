// Fuzzes what an upload of a recording goes through: format sniffing, libarchive unpacking with
// its hostile-archive checks (links, "..", bombs), the layout (Open3D, TUM, mimic.json) and the
// first frames' decoding. The only way out allowed is InputError.
#include <cstdint>

#include "core/error.hpp"
#include "learn/recording/open_recording.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mimic;
  const auto upload = fuzz::scratch() / "upload";
  fuzz::write_file(upload, data, size);
  // Small caps, so that a bomb is refused quickly rather than written out.
  const recording::ArchiveLimits limits{.max_entries = 64, .max_entry_bytes = 4 << 20, .max_total_bytes = 16 << 20};
  try {
    auto source = recording::open_recording(upload.string(), fuzz::scratch().string(), limits);
    recording::RgbdFrame frame;
    for (int i = 0; i < 3 && source->next(frame); ++i) {
    }
  } catch (const InputError& e) {
    fuzz::expected(e);
  }
  return 0;
}
