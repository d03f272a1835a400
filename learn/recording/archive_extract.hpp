#pragma once
// Unpacks a folder-of-frames archive (zip, tar, tar.gz, tar.xz, tar.zst; detected from the
// bytes, not the name) into a folder with libarchive, refusing what a hostile upload would use:
// links, absolute or ".." paths, and zip bombs (caps on entries, entry size and total size, and
// the free space the disk must keep).
// Frames are then read one by one from that folder: a recording is never held in memory.
#include <cstdint>
#include <string>

namespace mimic::recording {

struct ArchiveLimits {
  std::uint64_t max_entries = 200'000;
  std::uint64_t max_entry_bytes = 256ull << 20;  // one decompressed file
  std::uint64_t max_total_bytes = 16ull << 30;   // all decompressed files
  // The free space the destination's file system must keep while files are written (the server's
  // --min-free-space): unpacking stops, refused, before it would eat into it. Checked before the
  // first file and then every `free_space_check_bytes` written.
  std::uint64_t keep_free_bytes = 0;
  std::uint64_t free_space_check_bytes = 4ull << 20;
};

// Extracts regular files (and folders) of `archive` under `dest` (created; must not exist).
// Throws InputError("recording", ...) naming the reason; `dest` is removed on failure.
// Returns the number of files written.
std::uint64_t extract_archive(const std::string& archive, const std::string& dest, const ArchiveLimits& limits = {});

// True for the archive formats above (by magic bytes).
bool looks_like_archive(const std::string& path);

}  // namespace mimic::recording
