#pragma once
// What the HTTP face holds every request's header to, before a byte of body is read, beyond
// what Beast parses (docs/reliability.md#hostile-input):
//   - framing (RFC 9112, 6.1 and 6.3): a Transfer-Encoding whose final coding is not chunked is
//     a 400 and the connection closes (its body's length is unknowable: read as none, the body
//     would run as the next request); another coding before chunked is a 501;
//   - writes (POST, PUT, PATCH, DELETE; the trajectory batch, a read, aside) name this server in
//     Host: an IP address, localhost, this machine's name, or one of --allowed-hosts, so a page
//     whose own name was rebound to 127.0.0.1 (DNS rebinding) cannot write; and when they carry
//     an Origin (browsers always do on a cross-site write), it is this server's own (the same
//     host and port as Host) or one of --allowed-origins: a web page on another site cannot
//     upload, learn or delete through the user's browser, whatever the Content-Type.
// The web face at / is same-origin and keeps working. The gRPC face has no browser clients.
#include <optional>
#include <string>
#include <vector>

#include "server/http/api.hpp"

namespace mimic::server {

struct OriginPolicy {
  std::vector<std::string> allowed_hosts;    // names (no port), case-insensitive; "*": any
  std::vector<std::string> allowed_origins;  // scheme://host[:port], case-insensitive; "*": any
  std::string machine_name;                  // gethostname(): reaching the server by it is fine
  static OriginPolicy from(const std::vector<std::string>& hosts, const std::vector<std::string>& origins);
};

// The refusal of a header whose Transfer-Encoding cannot be framed safely (Beast took `chunked`
// as it found it); nullopt when it has none or ends in chunked alone.
std::optional<Response> check_framing(const http::fields& headers);

// True for requests that change state: every method but GET, HEAD and OPTIONS, except the
// batch of trajectories (a POST only because its queries do not fit a URL).
bool is_write(http::verb method, const std::string& path);

// The refusal of a write whose Host or Origin is not this server's (403, naming the header and
// the flag that would allow it); nullopt for reads and for writes that pass.
std::optional<Response> check_origin(const Request& request, const OriginPolicy& policy);

}  // namespace mimic::server
