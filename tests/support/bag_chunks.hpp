#pragma once
// rosbag v2 files rewritten for the tests and the bag fuzzer: every uncompressed chunk compressed
// (bz2 or lz4, as rosbag writes them), optionally edited first, and the offsets that point past
// it moved (the bag header's index_pos, the chunk infos' chunk_pos). So a fuzzer's mutations of
// a plain bag reach into compressed chunks, and a test can hide a lie inside one (issue 35,
// finding 1) without a committed blob.
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace mimic::test {

enum class ChunkCompression { bz2, lz4 };

// `edit` sees each chunk's records (decompressed) before they are compressed. nullopt when `bag`
// is not a walkable record structure (a fuzzer's input often is not).
std::optional<std::string> compress_chunks(std::string_view bag, ChunkCompression how,
                                           const std::function<void(std::string& records)>& edit = {});

// Sets the data length of the record at `offset` of `records` (a chunk's), as a lying writer would.
void set_data_length(std::string& records, std::size_t offset, std::uint32_t length);

}  // namespace mimic::test
