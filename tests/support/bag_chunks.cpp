#include "tests/support/bag_chunks.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace mimic::test {
namespace {

std::uint32_t u32(std::string_view d, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, d.data() + at, 4);
  return v;
}

void put_u32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

struct Field {
  std::string name, value;
};

struct Record {
  std::size_t at = 0;
  std::vector<Field> fields;
  std::string data;
  std::string* field(const std::string& name) {
    for (auto& f : fields)
      if (f.name == name) return &f.value;
    return nullptr;
  }
  std::string bytes() const {
    std::string header;
    for (const auto& f : fields) {
      put_u32(header, static_cast<std::uint32_t>(f.name.size() + 1 + f.value.size()));
      header += f.name + "=" + f.value;
    }
    std::string out;
    put_u32(out, static_cast<std::uint32_t>(header.size()));
    out += header;
    put_u32(out, static_cast<std::uint32_t>(data.size()));
    return out + data;
  }
};

std::optional<std::vector<Record>> records_of(std::string_view d, std::size_t pos) {
  std::vector<Record> out;
  while (pos < d.size()) {
    if (d.size() - pos < 8) return std::nullopt;
    const std::uint32_t hl = u32(d, pos);
    if (hl > d.size() - pos - 8) return std::nullopt;
    const std::uint32_t dl = u32(d, pos + 4 + hl);
    if (dl > d.size() - pos - 8 - hl) return std::nullopt;
    Record r;
    r.at = pos;
    for (std::size_t p = pos + 4; p < pos + 4 + hl;) {
      if (pos + 4 + hl - p < 4) return std::nullopt;
      const std::uint32_t n = u32(d, p);
      if (n > pos + 4 + hl - p - 4) return std::nullopt;
      const std::string_view f = d.substr(p + 4, n);
      const auto eq = f.find('=');
      if (eq == std::string_view::npos) return std::nullopt;
      r.fields.push_back({std::string(f.substr(0, eq)), std::string(f.substr(eq + 1))});
      p += 4 + n;
    }
    r.data = std::string(d.substr(pos + 8 + hl, dl));
    out.push_back(std::move(r));
    pos += 8 + hl + dl;
  }
  return out;
}

std::optional<std::string> compressed(std::string plain, ChunkCompression how) {
  std::string out(plain.size() + plain.size() / 100 + 1024, '\0');
  auto n = static_cast<unsigned int>(out.size());
  const int rc = how == ChunkCompression::bz2
                     ? BZ2_bzBuffToBuffCompress(out.data(), &n, plain.data(), static_cast<unsigned int>(plain.size()), 9, 0, 0)
                     : roslz4_buffToBuffCompress(plain.data(), static_cast<unsigned int>(plain.size()), out.data(), &n, 6);
  if (rc != 0) return std::nullopt;  // BZ_OK and ROSLZ4_OK
  out.resize(n);
  return out;
}

}  // namespace

void set_data_length(std::string& records, std::size_t offset, std::uint32_t length) {
  const std::uint32_t hl = u32(records, offset);
  std::memcpy(records.data() + offset + 4 + hl, &length, 4);
}

std::optional<std::string> compress_chunks(std::string_view bag, ChunkCompression how,
                                           const std::function<void(std::string&)>& edit) {
  constexpr std::size_t kMagic = 13;  // "#ROSBAG V2.0\n"
  if (bag.size() < kMagic) return std::nullopt;
  auto records = records_of(bag, kMagic);
  if (!records) return std::nullopt;
  for (auto& r : *records) {
    const std::string* op = r.field("op");
    std::string* method = r.field("compression");
    if (!op || *op != "\x05" || !method || *method != "none") continue;
    if (edit) edit(r.data);
    auto packed = compressed(r.data, how);
    if (!packed) return std::nullopt;
    *method = how == ChunkCompression::bz2 ? "bz2" : "lz4";
    r.data = std::move(*packed);
  }
  // Where each record lands now; then the offsets that name records, moved with them.
  std::map<std::uint64_t, std::uint64_t> moved;
  std::uint64_t pos = kMagic;
  for (const auto& r : *records) {
    moved[r.at] = pos;
    pos += r.bytes().size();
  }
  for (auto& r : *records)
    for (const char* name : {"index_pos", "chunk_pos"})
      if (std::string* v = r.field(name); v && v->size() == 8) {
        std::uint64_t at;
        std::memcpy(&at, v->data(), 8);
        if (const auto it = moved.find(at); it != moved.end()) std::memcpy(v->data(), &it->second, 8);
      }
  std::string out(bag.substr(0, kMagic));
  for (const auto& r : *records) out += r.bytes();
  return out;
}

}  // namespace mimic::test
