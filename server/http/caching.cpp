#include "server/http/caching.hpp"

#include <cstdint>
#include <cstdio>

namespace mimic::server {

std::string entity_tag(std::initializer_list<std::string_view> parts) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&h](unsigned char c) {
    h ^= c;
    h *= 1099511628211ull;
  };
  for (std::string_view p : parts) {
    for (std::size_t n = p.size(), i = 0; i < 8; ++i, n >>= 8) mix(static_cast<unsigned char>(n & 0xff));
    for (char c : p) mix(static_cast<unsigned char>(c));
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "\"%016llx\"", static_cast<unsigned long long>(h));
  return buf;
}

bool if_none_match_hits(const Request& r, const std::string& etag) {
  const std::string header = r.header(http::field::if_none_match);
  std::size_t at = 0;
  while (at < header.size()) {
    std::size_t end = header.find(',', at);
    if (end == std::string::npos) end = header.size();
    std::string_view tag(header.data() + at, end - at);
    while (!tag.empty() && (tag.front() == ' ' || tag.front() == '\t')) tag.remove_prefix(1);
    while (!tag.empty() && (tag.back() == ' ' || tag.back() == '\t')) tag.remove_suffix(1);
    if (tag == "*") return true;
    if (tag.starts_with("W/")) tag.remove_prefix(2);
    if (tag == etag) return true;
    at = end + 1;
  }
  return false;
}

void set_cache_headers(Response& res, const std::string& etag, bool by_accept) {
  res.headers["ETag"] = etag;
  res.headers["Cache-Control"] = kCacheControl;
  if (by_accept) res.headers["Vary"] = "Accept";
}

std::optional<Response> not_modified(const Request& r, const std::string& etag, bool by_accept) {
  if (!if_none_match_hits(r, etag)) return std::nullopt;
  Response res{http::status::not_modified, "", "", {}};
  set_cache_headers(res, etag, by_accept);
  return res;
}

std::string canonical_query(const Request& r) {
  std::string out;
  for (const auto& [k, v] : r.query)  // std::map: in key order
    out += std::to_string(k.size()) + ':' + k + std::to_string(v.size()) + ':' + v;
  return out;
}

}  // namespace mimic::server
