#include "learn/recording/bag_structure.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace mimic::recording {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
enum Op : std::uint8_t { message_data = 0x02, bag_header = 0x03, index_data = 0x04, chunk = 0x05, chunk_info = 0x06, connection = 0x07 };

std::uint32_t u32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;  // little-endian, as the format and every target of this build
}

// The bytes a walk reads: the file itself, or one decompressed chunk held in memory.
class Bytes {
 public:
  virtual ~Bytes() = default;
  // False when [at, at + n) cannot be read.
  virtual bool read(std::uint64_t at, char* out, std::size_t n) = 0;
};

class FileBytes final : public Bytes {
 public:
  explicit FileBytes(std::ifstream& in) : in_(in) {}
  bool read(std::uint64_t at, char* out, std::size_t n) override {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(out, static_cast<std::streamsize>(n));
    return static_cast<bool>(in_);
  }

 private:
  std::ifstream& in_;
};

class MemoryBytes final : public Bytes {
 public:
  explicit MemoryBytes(const std::string& data) : data_(data) {}
  bool read(std::uint64_t at, char* out, std::size_t n) override {
    if (at > data_.size() || n > data_.size() - at) return false;
    std::memcpy(out, data_.data() + at, n);
    return true;
  }

 private:
  const std::string& data_;
};

// Walks the records, reading headers only and skipping past data (a .bag may be gigabytes);
// each chunk's records are walked in turn, in the decompressed chunk. rosbag_storage later jumps
// to the offsets the index gives (the bag header's index_pos, each chunk info's chunk_pos, each
// index record's offsets into its chunk), so those must land on a record this walk saw.
class Walk {
 public:
  Walk(std::ifstream& in, std::uint64_t file_size, const BagLimits& limits) : file_(in), size_(file_size), limits_(limits) {}

  void run() {
    records(file_, kMagic.size(), size_);
    if (index_pos_ && *index_pos_ != 0 && !std::binary_search(top_.begin(), top_.end(), *index_pos_))
      refuse_top(0, "(the bag header) points its index at no record");
    for (const auto& [at, where] : chunk_pos_)
      if (!std::binary_search(chunks_.begin(), chunks_.end(), where)) refuse_top(at, "points at no chunk");
  }

 private:
  [[noreturn]] static void refuse_top(std::uint64_t at, const std::string& why) {
    throw InputError("recording", "corrupt or truncated .bag: the record at byte " + std::to_string(at) + " " + why);
  }
  // A record of the walk under way: a top-level one by its byte in the file, one inside a chunk
  // by its offset in the decompressed chunk and the chunk's byte.
  [[noreturn]] void refuse(std::uint64_t at, const std::string& why) const {
    if (!in_chunk_) refuse_top(at, why);
    throw InputError("recording", "corrupt or truncated .bag: the record at offset " + std::to_string(at) +
                                      " of the chunk at byte " + std::to_string(chunk_at_) + " " + why);
  }

  // A record header's fields: "name=value" entries, each after its 4-byte length.
  std::map<std::string, std::string_view> fields_of(std::string_view header, std::uint64_t at) const {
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
                                             std::size_t bytes, std::uint64_t at) const {
    const auto it = f.find(name);
    if (it == f.end()) return std::nullopt;
    if (it->second.size() != bytes) refuse(at, std::string("has a '") + name + "' field of the wrong size");
    std::uint64_t v = 0;
    std::memcpy(&v, it->second.data(), bytes);
    return v;
  }

  void records(Bytes& src, std::uint64_t begin, std::uint64_t end) {
    std::uint64_t pos = begin;
    std::string header;
    char len[4];
    while (pos < end) {
      const std::uint64_t at = pos - (in_chunk_ ? begin : 0);
      if (end - pos < 8) refuse(at, "is cut short");
      if (!src.read(pos, len, 4)) refuse(at, "cannot be read");
      const std::uint32_t header_len = u32(len);
      if (header_len > limits_.max_header_bytes || header_len > end - pos - 8)
        refuse(at, "has a header of " + std::to_string(header_len) + " bytes, past the end of its space");
      header.resize(header_len);
      if (!src.read(pos + 4, header.data(), header_len) || !src.read(pos + 4 + header_len, len, 4)) refuse(at, "cannot be read");
      const std::uint32_t data_len = u32(len);
      const std::uint64_t data_begin = pos + 8 + header_len;
      if (data_len > end - data_begin) refuse(at, "has " + std::to_string(data_len) + " bytes of data, past the end of its space");
      pos = data_begin + data_len;
      (in_chunk_ ? inner_ : top_).push_back(at);  // index records give offsets within the decompressed chunk
      record(src, at, header, data_begin, data_len);
    }
  }

  void record(Bytes& src, std::uint64_t at, const std::string& header, std::uint64_t data_begin, std::uint32_t data_len) {
    const auto f = fields_of(header, at);
    const auto op = integer_field(f, "op", 1, at);
    if (!op) refuse(at, "has no 'op' field");
    if (in_chunk_ && *op != message_data && *op != connection) refuse(at, "is a record a chunk cannot hold");
    switch (*op) {
      case bag_header:
        index_pos_ = integer_field(f, "index_pos", 8, at);
        break;
      case chunk: walk_chunk(at, f, data_begin, data_len); break;
      case index_data: {  // follows its chunk: count x (time: 8 bytes, offset into the chunk: 4)
        const auto count = integer_field(f, "count", 4, at);
        if (!count || static_cast<std::uint64_t>(*count) * 12 != data_len) refuse(at, "is an index whose count is not its length");
        if (chunks_.empty()) refuse(at, "is an index before any chunk");
        std::string data(data_len, '\0');
        if (!src.read(data_begin, data.data(), data_len)) refuse(at, "cannot be read");
        for (std::uint64_t k = 0; k < *count; ++k) {
          const std::uint32_t offset = u32(data.data() + 12 * k + 8);
          if (!std::binary_search(inner_.begin(), inner_.end(), offset))
            refuse(at, "indexes a message at an offset where its chunk has none");
        }
        break;
      }
      case chunk_info: {  // data: count x (connection id: 4 bytes, message count: 4)
        const auto where = integer_field(f, "chunk_pos", 8, at);
        if (!where) refuse(at, "is a chunk info without its chunk_pos");
        const auto count = integer_field(f, "count", 4, at);
        if (!count || static_cast<std::uint64_t>(*count) * 8 != data_len) refuse(at, "is a chunk info whose count is not its length");
        chunk_pos_.emplace_back(at, *where);
        break;
      }
      case message_data: case connection:
        break;
      default:
        refuse(at, "has an unknown op " + std::to_string(*op));
    }
  }

  // A chunk's records, walked where rosbag_storage will read them: in the decompressed bytes.
  void walk_chunk(std::uint64_t at, const std::map<std::string, std::string_view>& f, std::uint64_t data_begin,
                  std::uint32_t data_len) {
    const auto size = integer_field(f, "size", 4, at);
    const auto compression = f.find("compression");
    if (!size || compression == f.end()) refuse(at, "is a chunk without its size or compression");
    if (*size > limits_.max_chunk_bytes)
      refuse(at, "is a chunk of " + std::to_string(*size) + " bytes decompressed, over the limit of " +
                     std::to_string(limits_.max_chunk_bytes));
    const std::string_view method = compression->second;
    if (method != "none" && method != "bz2" && method != "lz4") refuse(at, "is a chunk with an unknown compression");
    chunks_.push_back(at);
    inner_.clear();
    if (method == "none") {
      if (*size != data_len) refuse(at, "is an uncompressed chunk whose size is not its data length");
      enter_chunk(at);
      records(file_, data_begin, data_begin + data_len);
      in_chunk_ = false;
      return;
    }
    // bz2 and lz4 never grow data by more than a small fraction; more is not a chunk of `size`.
    if (data_len > *size + *size / 8 + 4096) refuse(at, "is a compressed chunk larger than its decompressed size");
    std::string packed(data_len, '\0');
    if (!file_.read(data_begin, packed.data(), data_len)) refuse(at, "cannot be read");
    std::string plain(*size, '\0');
    auto out_len = static_cast<unsigned int>(*size);
    const bool ok = *size > 0 &&
                    (method == "bz2"
                         ? BZ2_bzBuffToBuffDecompress(plain.data(), &out_len, packed.data(), data_len, 0, 0) == BZ_OK
                         : roslz4_buffToBuffDecompress(packed.data(), data_len, plain.data(), &out_len) == ROSLZ4_OK);
    if (!ok || out_len != *size)
      refuse(at, "is a " + std::string(method) + " chunk that does not decompress to its declared " + std::to_string(*size) + " bytes");
    packed = std::string();
    MemoryBytes inner(plain);
    enter_chunk(at);
    records(inner, 0, plain.size());
    in_chunk_ = false;
  }

  void enter_chunk(std::uint64_t at) {
    in_chunk_ = true;
    chunk_at_ = at;
  }

  FileBytes file_;
  std::uint64_t size_;
  const BagLimits& limits_;
  std::vector<std::uint64_t> top_, chunks_, inner_;  // record starts (increasing)
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_pos_;
  std::optional<std::uint64_t> index_pos_;
  bool in_chunk_ = false;
  std::uint64_t chunk_at_ = 0;
};

}  // namespace

void check_bag_structure(const std::string& path, const BagLimits& limits) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError("recording", "cannot read the .bag file");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  char magic[13] = {};
  in.seekg(0);
  in.read(magic, 13);
  if (size < kMagic.size() || std::string_view(magic, 13) != kMagic) throw InputError("recording", "not a rosbag v2 (.bag) file");
  Walk(in, size, limits).run();
}

}  // namespace mimic::recording
