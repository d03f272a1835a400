#include "learn/recording/bag_structure.hpp"

#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string_view>
#include <string>

#include "core/error.hpp"

namespace mimic::recording {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
enum Op : std::uint8_t { message_data = 0x02, bag_header = 0x03, index_data = 0x04, chunk = 0x05, chunk_info = 0x06, connection = 0x07 };

[[noreturn]] void refuse(std::uint64_t at, const std::string& why) {
  throw InputError("recording", "corrupt or truncated .bag: the record at byte " + std::to_string(at) + " " + why);
}

std::uint32_t u32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;  // little-endian, as the format and every target of this build
}

// A record header's fields: "name=value" entries, each after its 4-byte length.
std::map<std::string, std::string_view> fields_of(std::string_view header, std::uint64_t at) {
  std::map<std::string, std::string_view> out;
  std::size_t pos = 0;
  while (pos < header.size()) {
    if (header.size() - pos < 4) refuse(at, "has a header field cut short");
    const std::uint32_t len = u32(header.data() + pos);
    pos += 4;
    if (len > header.size() - pos) refuse(at, "has a header field longer than its header");
    const std::string_view field = header.substr(pos, len);
    const auto eq = field.find('=');
    if (eq == std::string_view::npos) refuse(at, "has a header field without '='");
    out[std::string(field.substr(0, eq))] = field.substr(eq + 1);
    pos += len;
  }
  return out;
}

std::optional<std::uint64_t> integer_field(const std::map<std::string, std::string_view>& f, const char* name,
                                           std::size_t bytes, std::uint64_t at) {
  const auto it = f.find(name);
  if (it == f.end()) return std::nullopt;
  if (it->second.size() != bytes) refuse(at, std::string("has a '") + name + "' field of the wrong size");
  std::uint64_t v = 0;
  std::memcpy(&v, it->second.data(), bytes);
  return v;
}

// Walks the records in [begin, end) of the file, reading headers only and seeking past data (a
// .bag may be gigabytes); an uncompressed chunk's records are walked in turn.
void walk(std::ifstream& in, std::uint64_t begin, std::uint64_t end, std::uint64_t file_size, const BagLimits& limits,
          bool top_level) {
  std::uint64_t pos = begin;
  std::string header;
  char len[4];
  while (pos < end) {
    const std::uint64_t at = pos;
    if (end - pos < 4) refuse(at, "is cut short");
    in.seekg(static_cast<std::streamoff>(pos));
    in.read(len, 4);
    const std::uint32_t header_len = u32(len);
    if (header_len > limits.max_header_bytes || header_len > end - pos - 4)
      refuse(at, "has a header of " + std::to_string(header_len) + " bytes, past the end of its space");
    header.resize(header_len);
    in.read(header.data(), header_len);
    pos += 4 + header_len;
    if (end - pos < 4) refuse(at, "has no data length");
    in.read(len, 4);
    const std::uint32_t data_len = u32(len);
    if (!in) refuse(at, "cannot be read");
    if (data_len > end - pos - 4) refuse(at, "has " + std::to_string(data_len) + " bytes of data, past the end of its space");
    const std::uint64_t data_begin = pos + 4;
    pos = data_begin + data_len;

    const auto f = fields_of(header, at);
    const auto op = integer_field(f, "op", 1, at);
    if (!op) refuse(at, "has no 'op' field");
    switch (*op) {
      case bag_header:
        if (!top_level) refuse(at, "is a bag header inside a chunk");
        if (auto index = integer_field(f, "index_pos", 8, at); index && *index > file_size)
          refuse(at, "points its index past the end of the file");
        break;
      case chunk: {
        if (!top_level) refuse(at, "is a chunk inside a chunk");
        const auto size = integer_field(f, "size", 4, at);
        const auto compression = f.find("compression");
        if (!size || compression == f.end()) refuse(at, "is a chunk without its size or compression");
        if (*size > limits.max_chunk_bytes)
          refuse(at, "is a chunk of " + std::to_string(*size) + " bytes decompressed, over the limit of " +
                         std::to_string(limits.max_chunk_bytes));
        if (compression->second == "none") {
          if (*size != data_len) refuse(at, "is an uncompressed chunk whose size is not its data length");
          walk(in, data_begin, data_begin + data_len, file_size, limits, false);
        } else if (compression->second != "lz4" && compression->second != "bz2") {
          refuse(at, "is a chunk with an unknown compression");
        }
        break;
      }
      case chunk_info:
        if (!top_level) refuse(at, "is a chunk info inside a chunk");
        if (auto where = integer_field(f, "chunk_pos", 8, at); !where || *where >= file_size)
          refuse(at, "points at a chunk outside the file");
        break;
      case message_data: case index_data: case connection:
        break;
      default:
        refuse(at, "has an unknown op " + std::to_string(*op));
    }
  }
}

}  // namespace

void check_bag_structure(const std::string& path, const BagLimits& limits) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError("recording", "cannot read the .bag file");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  char magic[13] = {};
  in.seekg(0);
  in.read(magic, 13);
  if (size < kMagic.size() || std::string_view(magic, 13) != kMagic) throw InputError("recording", "not a rosbag v2 (.bag) file");
  walk(in, kMagic.size(), size, size, limits, true);
}

}  // namespace mimic::recording
