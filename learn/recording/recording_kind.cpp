#include "learn/recording/recording_kind.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <initializer_list>

namespace mimic::recording {

RecordingKind sniff_recording(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return RecordingKind::folder;
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 512> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n == 0) return RecordingKind::unknown;
  const auto starts = [&](std::initializer_list<unsigned char> magic) {
    return n >= magic.size() && std::equal(magic.begin(), magic.end(), head.begin());
  };
  if (starts({'P', 'K', 3, 4}) || starts({'P', 'K', 5, 6})) return RecordingKind::zip;  // or an empty zip
  if (starts({0x1f, 0x8b})) return RecordingKind::gzip;
  if (starts({0xfd, '7', 'z', 'X', 'Z', 0})) return RecordingKind::xz;
  if (starts({0x28, 0xb5, 0x2f, 0xfd})) return RecordingKind::zstd;
  if (n >= 262 && std::equal(head.begin() + 257, head.begin() + 262, "ustar")) return RecordingKind::tar;
  if (starts({'#', 'R', 'O', 'S', 'B', 'A', 'G', ' ', 'V', '2', '.', '0', '\n'})) return RecordingKind::bag;
  // A UTF-8 byte-order mark (some editors write one) comes before the text it marks.
  const auto end = head.begin() + static_cast<long>(n);
  const auto text_start = starts({0xef, 0xbb, 0xbf}) ? head.begin() + 3 : head.begin();
  const auto first = std::find_if(text_start, end, [](unsigned char c) { return c != ' ' && c != '\t' && c != '\r' && c != '\n'; });
  if (first != end && (*first == '{' || *first == '[')) return RecordingKind::json;
  // Text: tabs and line ends, no other control bytes (UTF-8 multibyte sequences are >= 0x80).
  const bool text = std::all_of(head.begin(), end, [](unsigned char c) {
    return c >= 0x20 || c == '\t' || c == '\n' || c == '\r';
  });
  return text ? RecordingKind::csv : RecordingKind::unknown;
}

std::string media_type_of(RecordingKind kind) {
  switch (kind) {
    case RecordingKind::csv: return "text/csv";
    case RecordingKind::json: return "application/json";
    case RecordingKind::zip: return "application/zip";
    case RecordingKind::tar: return "application/x-tar";
    case RecordingKind::gzip: return "application/gzip";
    case RecordingKind::xz: return "application/x-xz";
    case RecordingKind::zstd: return "application/zstd";
    case RecordingKind::bag: return "application/x-rosbag";
    case RecordingKind::folder:
    case RecordingKind::unknown: break;
  }
  return "";
}

std::string upload_format_of(RecordingKind kind) {
  switch (kind) {
    case RecordingKind::csv: return "csv";
    case RecordingKind::json: return "json";
    case RecordingKind::zip:
    case RecordingKind::tar:
    case RecordingKind::gzip:
    case RecordingKind::xz:
    case RecordingKind::zstd: return "archive";
    case RecordingKind::bag: return "bag";
    case RecordingKind::folder:
    case RecordingKind::unknown: break;
  }
  return "";
}

std::string describe(RecordingKind kind) {
  switch (kind) {
    case RecordingKind::csv: return "text (a CSV)";
    case RecordingKind::json: return "a JSON document";
    case RecordingKind::zip: return "a zip archive";
    case RecordingKind::tar: return "a tar archive";
    case RecordingKind::gzip: return "a gzip-compressed archive";
    case RecordingKind::xz: return "an xz-compressed archive";
    case RecordingKind::zstd: return "a zstd-compressed archive";
    case RecordingKind::bag: return "a rosbag (.bag)";
    case RecordingKind::folder: return "a folder";
    case RecordingKind::unknown: break;
  }
  return "of no kind Mimic reads";
}

}  // namespace mimic::recording
