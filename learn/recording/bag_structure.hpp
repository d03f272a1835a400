#pragma once
// A check of a rosbag v2 file's record structure before rosbag_storage reads it. rosbag_storage
// trusts every length it reads: a 50 KB upload whose header claims a 2 GB record makes it
// allocate 2 GB, and a message record inside a compressed chunk claiming 2 GB of data makes it
// read past its buffer (both found by attack and fuzzing; docs/reliability.md). Here every
// record's header and data must fit in the file, every header field in its header, and the
// offsets the index points at must lie on records. Every chunk is walked record by record: an
// uncompressed one in place, a bz2 or lz4 one decompressed first (as rosbag_storage will, to its
// declared size and no further), so a chunk's messages and connections are held to the same
// rules whatever their compression.
#include <cstdint>
#include <string>

namespace mimic::recording {

struct BagLimits {
  // One decompressed chunk, which rosbag_storage allocates whole: rosbag and realsense-viewer
  // write chunks of about 768 KiB, or one message (a 1280x720 RGB frame is 2.8 MB) when larger.
  std::uint64_t max_chunk_bytes = 64ull << 20;
  std::uint32_t max_header_bytes = 1u << 20;      // one record header
};

// Throws InputError("recording", ...) naming the record at fault (a record inside a chunk by the
// chunk's position and its offset within the decompressed chunk).
void check_bag_structure(const std::string& path, const BagLimits& limits = {});

}  // namespace mimic::recording
