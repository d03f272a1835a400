#pragma once
// A check of a rosbag v2 file's record structure before rosbag_storage reads it. rosbag_storage
// trusts every length it reads: a 50 KB upload whose header claims a 2 GB record makes it
// allocate 2 GB (found by tests/fuzz/bag_fuzzer). Here every record's header and data must fit
// in the file, every header field in its header, chunks decompress to a bounded size, and the
// offsets the index points at lie inside the file. Uncompressed chunks are walked record by record
// too (compressed ones are checked by their declared size).
#include <cstdint>
#include <string>

namespace mimic::recording {

struct BagLimits {
  // One decompressed chunk, which rosbag_storage allocates whole: rosbag and realsense-viewer
  // write chunks of about 768 KiB, or one message (a 1280x720 RGB frame is 2.8 MB) when larger.
  std::uint64_t max_chunk_bytes = 64ull << 20;
  std::uint32_t max_header_bytes = 1u << 20;      // one record header
};

// Throws InputError("recording", ...) naming the record at fault.
void check_bag_structure(const std::string& path, const BagLimits& limits = {});

}  // namespace mimic::recording
