#pragma once
// HTTP caching for replies that are a function of immutable content (RFC 9110 8.8.3 and 13.1.2,
// RFC 9111 5.2): a version's document, and a trajectory, which a rollout of the same skill digest
// and query always gives byte for byte. A strong ETag from what determines the bytes, so a
// matching If-None-Match is answered 304 before any work; Cache-Control immutable where the URL
// pins the content (a version number), no-cache (revalidate) where it may move (latest, alias).
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "server/api.hpp"

namespace mimic::server {

inline constexpr const char* kCacheImmutable = "public, max-age=31536000, immutable";
inline constexpr const char* kCacheRevalidate = "no-cache";

// "\"<16 hex digits>\"": FNV-1a 64 over the parts, each followed by a separator byte.
std::string entity_tag(std::initializer_list<std::string_view> parts);

// True when the request's If-None-Match lists `etag` or is "*" (weak comparison: a W/ prefix is
// ignored, as RFC 9110 13.1.2 asks for GET and HEAD).
bool none_match(const Request& r, const std::string& etag);

// The 304 when If-None-Match matches, else nothing; set_cache_headers for the 200.
std::optional<Response> not_modified(const Request& r, const std::string& etag, const char* cache_control);
void set_cache_headers(Response& res, const std::string& etag, const char* cache_control);

// The query as one canonical string ("k=v&..." in key order), for entity_tag.
std::string canonical_query(const Request& r);

}  // namespace mimic::server
