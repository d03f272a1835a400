#include "server/caching.hpp"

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
    for (char c : p) mix(static_cast<unsigned char>(c));
    mix(0);  // "ab" + "c" differs from "a" + "bc"
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "\"%016llx\"", static_cast<unsigned long long>(h));
  return buf;
}

bool none_match(const Request& r, const std::string& etag) {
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

void set_cache_headers(Response& res, const std::string& etag, const char* cache_control) {
  res.headers["ETag"] = etag;
  res.headers["Cache-Control"] = cache_control;
}

std::optional<Response> not_modified(const Request& r, const std::string& etag, const char* cache_control) {
  if (!none_match(r, etag)) return std::nullopt;
  Response res{http::status::not_modified, "", "", {}};
  set_cache_headers(res, etag, cache_control);
  return res;
}

std::string canonical_query(const Request& r) {
  std::string out;
  for (const auto& [k, v] : r.query) out += k + '=' + v + '&';  // std::map: in key order
  return out;
}

}  // namespace mimic::server
