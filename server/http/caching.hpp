#pragma once
// HTTP caching for replies that are a function of what the request names (RFC 9110 8.8.3 and
// 13.1.2, RFC 9111 5.2): a version's document, and a trajectory, which the same build rolls out
// byte for byte from the same skill digest, format and query. A strong ETag from what determines
// the bytes, so a matching If-None-Match is answered 304 before any work. Cache-Control is
// no-cache (store, but revalidate): immutable would be untrue, since a library deleted and learned
// again reuses its version numbers for other skills. A reply whose format Accept chose says
// Vary: Accept.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "server/http/api.hpp"

namespace mimic::server {

inline constexpr const char* kCacheControl = "no-cache";

// "\"<16 hex digits>\"": FNV-1a 64 over the parts, each part's length first (one-to-one).
std::string entity_tag(std::initializer_list<std::string_view> parts);

// True when the request's If-None-Match lists `etag` or is "*", that is when the condition fails
// and a 304 is due (weak comparison: a W/ prefix is ignored, as RFC 9110 13.1.2 asks for GET).
bool if_none_match_hits(const Request& r, const std::string& etag);

// The 304 when If-None-Match hits, else nothing; set_cache_headers for the 200. `by_accept`: the
// format came from Accept (Vary: Accept).
std::optional<Response> not_modified(const Request& r, const std::string& etag, bool by_accept);
void set_cache_headers(Response& res, const std::string& etag, bool by_accept);

// The query as one string, in key order, each key and value length-prefixed (one-to-one), for
// entity_tag.
std::string canonical_query(const Request& r);

}  // namespace mimic::server
