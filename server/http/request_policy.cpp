#include "server/http/request_policy.hpp"

#include <arpa/inet.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>

namespace mimic::server {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool listed(const std::vector<std::string>& list, const std::string& value) {
  return std::any_of(list.begin(), list.end(), [&](const std::string& v) { return v == "*" || lower(v) == value; });
}

// "host:port" or "[v6]:port" -> the host alone (brackets kept off).
std::string host_of(const std::string& authority) {
  if (authority.starts_with('[')) {
    const auto end = authority.find(']');
    return end == std::string::npos ? authority : authority.substr(1, end - 1);
  }
  const auto colon = authority.find(':');
  return colon == std::string::npos ? authority : authority.substr(0, colon);
}

bool is_ip_literal(const std::string& host) {
  unsigned char buf[16];
  return ::inet_pton(AF_INET, host.c_str(), buf) == 1 || ::inet_pton(AF_INET6, host.c_str(), buf) == 1;
}

// An authority without the scheme's default port, so http://x and Host x:80 compare equal.
std::string without_default_port(std::string authority, std::string_view scheme) {
  const std::string port = scheme == "https" ? ":443" : ":80";
  if (authority.ends_with(port)) authority.resize(authority.size() - port.size());
  return authority;
}

Response refused(const std::string& code, const std::string& message, const std::string& field) {
  return error_response(http::status::forbidden, code, message, field);
}

}  // namespace

OriginPolicy OriginPolicy::from(const std::vector<std::string>& hosts, const std::vector<std::string>& origins) {
  OriginPolicy p;
  for (const auto& h : hosts)
    if (!trim(h).empty()) p.allowed_hosts.push_back(lower(trim(h)));
  for (const auto& o : origins)
    if (!trim(o).empty()) p.allowed_origins.push_back(lower(trim(o)));
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) == 0) p.machine_name = lower(name);
  return p;
}

std::optional<Response> check_framing(const http::fields& headers) {
  std::string codings;
  for (auto range = headers.equal_range(http::field::transfer_encoding); range.first != range.second; ++range.first)
    codings += (codings.empty() ? "" : ", ") + std::string(range.first->value());
  if (headers.count(http::field::transfer_encoding) == 0) return std::nullopt;
  std::vector<std::string> list;
  for (std::size_t at = 0; at <= codings.size();) {
    const auto comma = std::min(codings.find(',', at), codings.size());
    std::string_view coding = trim(std::string_view(codings).substr(at, comma - at));
    coding = trim(coding.substr(0, coding.find(';')));  // transfer parameters
    if (!coding.empty()) list.push_back(lower(coding));
    at = comma + 1;
  }
  if (list.empty() || list.back() != "chunked")
    return error_response(http::status::bad_request, "bad_transfer_encoding",
                          "Transfer-Encoding '" + codings + "' does not end in chunked, so the request's length cannot be "
                          "known: refused, and the connection closed (RFC 9112, 6.3)", "Transfer-Encoding");
  if (list.size() > 1)
    return error_response(http::status::not_implemented, "unsupported_transfer_encoding",
                          "Transfer-Encoding '" + codings + "': only chunked is understood", "Transfer-Encoding");
  if (headers.count(http::field::content_length))
    return error_response(http::status::bad_request, "bad_transfer_encoding",
                          "a request may have Content-Length or Transfer-Encoding, not both (RFC 9112, 6.3)", "Content-Length");
  return std::nullopt;
}

bool is_write(http::verb method, const std::string& path) {
  if (method == http::verb::get || method == http::verb::head || method == http::verb::options) return false;
  const bool batch_read = method == http::verb::post && path.starts_with("/v1/libraries/") && path.ends_with("/trajectories");
  return !batch_read;
}

std::optional<Response> check_origin(const Request& r, const OriginPolicy& policy) {
  if (!is_write(r.method, r.path)) return std::nullopt;
  const std::string authority = lower(trim(r.header(http::field::host)));
  if (authority.empty())
    return error_response(http::status::bad_request, "missing_host", "a write needs a Host header (RFC 9112, 3.2)", "Host");
  const std::string host = host_of(authority);
  const bool host_ok = listed(policy.allowed_hosts, host) || is_ip_literal(host) || host == "localhost" ||
                       host.ends_with(".localhost") || (!policy.machine_name.empty() && host == policy.machine_name);
  if (!host_ok)
    return refused("host_not_allowed",
                   "a write sent to Host '" + authority + "' is refused: this server takes writes addressed to its IP "
                   "addresses, localhost" + (policy.machine_name.empty() ? "" : " or " + policy.machine_name) +
                       " (a page whose name was rebound to this machine must not write); to use this name, start mimicd "
                       "with --allowed-hosts " + host, "Host");
  const std::string origin = lower(trim(r.header(http::field::origin)));
  if (origin.empty()) {
    // No Origin: not a browser's cross-site write, unless its fetch metadata says it is.
    if (lower(trim(std::string(r.headers["Sec-Fetch-Site"]))) == "cross-site")
      return refused("cross_origin", "a write from another site's page is refused (Sec-Fetch-Site: cross-site)", "Origin");
    return std::nullopt;
  }
  if (listed(policy.allowed_origins, origin)) return std::nullopt;
  const auto scheme_end = origin.find("://");
  if (origin != "null" && scheme_end != std::string::npos) {
    const std::string scheme = origin.substr(0, scheme_end), origin_authority = origin.substr(scheme_end + 3);
    if (without_default_port(origin_authority, scheme) == without_default_port(authority, scheme)) return std::nullopt;
  }
  return refused("cross_origin",
                 "a write from the page at '" + origin + "' is refused: mimicd takes writes only from its own pages "
                 "(http://" + authority + "); to allow that site, start mimicd with --allowed-origins " + origin, "Origin");
}

}  // namespace mimic::server
