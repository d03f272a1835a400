#include "learn/recording/archive_extract.hpp"

#include <archive.h>
#include <archive_entry.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "learn/recording/recording_kind.hpp"

namespace mimic::recording {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void refuse(const std::string& why) { throw InputError("recording", why); }

// libarchive's message for the last failure; it may have none (NULL), found by the fuzzer.
std::string error_of(archive* a) {
  const char* e = archive_error_string(a);
  return e ? e : "no reason given";
}

// A relative path of plain components ("a/b.png"); refuses absolute paths, "..", and empties.
fs::path safe_relative(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos)
    refuse("archive entry '" + name + "' has an absolute or non-portable path");
  fs::path out;
  for (const auto& part : fs::path(name)) {
    const std::string p = part.string();
    if (p == "..") refuse("archive entry '" + name + "' leaves the archive (..)");
    if (p.empty() || p == ".") continue;
    out /= part;
  }
  return out;
}

// Bytes an unprivileged writer may still put on the file system of `dir` (none known: no limit).
std::uint64_t free_bytes(const fs::path& dir) {
  struct statvfs info {};
  if (::statvfs(dir.c_str(), &info) != 0) return UINT64_MAX;
  return static_cast<std::uint64_t>(info.f_bavail) * info.f_frsize;
}

void keep_free(const fs::path& dir, const ArchiveLimits& limits) {
  if (limits.keep_free_bytes == 0) return;
  if (free_bytes(dir) < limits.keep_free_bytes)
    refuse("the archive unpacks to more than the disk can hold while keeping " +
           std::to_string(limits.keep_free_bytes >> 20) + " MiB free (--min-free-space); nothing was kept");
}

// Why an extracted file could not be written, without the machine's paths: the errno of the
// failed call, or a name the archive gives twice (a file and a folder of one name).
[[noreturn]] void cannot_write(const std::string& name, int err) {
  if (err == ENOSPC || err == EDQUOT) refuse("the disk the archive is unpacked to is full; nothing was kept");
  if (err == EFBIG) refuse("archive entry '" + name + "' is larger than a file extraction may write");
  if (err == EEXIST || err == EISDIR || err == ENOTDIR)
    refuse("archive entry '" + name + "' clashes with another entry of the same name (a file and a folder)");
  refuse("archive entry '" + name + "' cannot be written: " + std::strerror(err));
}

struct ArchiveCloser {
  void operator()(archive* a) const { archive_read_free(a); }
};

}  // namespace

bool looks_like_archive(const std::string& path) { return upload_format_of(sniff_recording(path)) == "archive"; }

std::uint64_t extract_archive(const std::string& path, const std::string& dest, const ArchiveLimits& limits) {
  std::unique_ptr<archive, ArchiveCloser> a(archive_read_new());
  archive_read_support_filter_gzip(a.get());
  archive_read_support_filter_xz(a.get());
  archive_read_support_filter_zstd(a.get());
  archive_read_support_format_zip(a.get());
  archive_read_support_format_tar(a.get());
  archive_read_support_format_gnutar(a.get());
  if (archive_read_open_filename(a.get(), path.c_str(), 1 << 16) != ARCHIVE_OK)
    refuse(std::string("not a readable archive: ") + error_of(a.get()));

  const fs::path root(dest);
  fs::create_directories(root.parent_path());
  if (!fs::create_directory(root)) refuse("extraction folder exists already");
  std::uint64_t entries = 0, files = 0, total = 0, since_check = 0;
  try {
    keep_free(root, limits);
    archive_entry* entry = nullptr;
    std::vector<char> buffer(1 << 16);
    for (;;) {
      const int rc = archive_read_next_header(a.get(), &entry);
      if (rc == ARCHIVE_EOF) break;
      if (rc != ARCHIVE_OK && rc != ARCHIVE_WARN) refuse(std::string("corrupt archive: ") + error_of(a.get()));
      if (++entries > limits.max_entries) refuse("archive has more than " + std::to_string(limits.max_entries) + " entries");
      const char* raw_name = archive_entry_pathname(entry);
      const std::string name = raw_name ? raw_name : "";
      const auto type = archive_entry_filetype(entry);
      if (archive_entry_symlink(entry) || archive_entry_hardlink(entry) || type == AE_IFLNK)
        refuse("archive entry '" + name + "' is a link; links are not accepted");
      const fs::path rel = safe_relative(name);
      if (type == AE_IFDIR) {
        std::error_code made;
        if (!rel.empty()) fs::create_directories(root / rel, made);
        if (made) cannot_write(name, made.value() == EEXIST ? ENOTDIR : made.value());
        continue;
      }
      if (type != AE_IFREG) refuse("archive entry '" + name + "' is not a regular file");
      if (rel.empty()) refuse("archive entry with an empty name");
      if (archive_entry_size_is_set(entry) && static_cast<std::uint64_t>(archive_entry_size(entry)) > limits.max_entry_bytes)
        refuse("archive entry '" + name + "' is larger than " + std::to_string(limits.max_entry_bytes >> 20) + " MiB");
      const fs::path out_path = root / rel;
      std::error_code made;
      fs::create_directories(out_path.parent_path(), made);
      if (made) cannot_write(name, made.value());
      if (fs::is_directory(out_path, made)) cannot_write(name, EISDIR);  // a file of the same name is replaced
      errno = 0;
      std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
      if (!out) cannot_write(name, errno ? errno : EIO);
      // Count decompressed bytes as they come: the declared size of a zip bomb is a lie.
      std::uint64_t written = 0;
      for (;;) {
        const la_ssize_t got = archive_read_data(a.get(), buffer.data(), buffer.size());
        if (got < 0) refuse("corrupt archive entry '" + name + "': " + error_of(a.get()));
        if (got == 0) break;
        written += static_cast<std::uint64_t>(got), total += static_cast<std::uint64_t>(got);
        if (written > limits.max_entry_bytes)
          refuse("archive entry '" + name + "' expands beyond " + std::to_string(limits.max_entry_bytes >> 20) + " MiB");
        if (total > limits.max_total_bytes)
          refuse("archive expands beyond " + std::to_string(limits.max_total_bytes >> 20) + " MiB in all");
        errno = 0;
        if (!out.write(buffer.data(), got)) cannot_write(name, errno ? errno : EIO);
        since_check += static_cast<std::uint64_t>(got);
        if (since_check >= limits.free_space_check_bytes) {
          if (!out.flush()) cannot_write(name, errno ? errno : EIO);
          keep_free(root, limits);
          since_check = 0;
        }
      }
      errno = 0;
      if (!out.flush()) cannot_write(name, errno ? errno : EIO);
      ++files;
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(root, ec);
    throw;
  }
  return files;
}

}  // namespace mimic::recording
