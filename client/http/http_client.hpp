#pragma once
// The mimic CLI's HTTP client (libcurl): http:// and https:// servers, IPv6 literals
// (http://[::1]:8080), a path prefix kept (https://lab.example/mimic -> .../mimic/v1/...),
// JSON requests, streamed file uploads with progress, and the two ways a call fails told apart:
// the server refused (ServerError, with its status) or could not be reached (ConnectionError).
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace mimic::cli {

struct HttpReply {
  int status = 0;
  std::string content_type;
  std::string body;
  std::map<std::string, std::string> headers;  // names in lower case
  nlohmann::json json() const;
};

// The server answered, with an error (or with something that is not what was asked for).
class ServerError : public std::runtime_error {
 public:
  explicit ServerError(const std::string& what, int status = 0) : std::runtime_error(what), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

// No answer: refused connection, unknown host, TLS failure, timeout.
class ConnectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bytes sent so far and in all (an upload's body).
using UploadProgress = std::function<void(std::uint64_t sent, std::uint64_t total)>;

class HttpClient {
 public:
  // url: http[s]://HOST[:PORT][/PREFIX]; token: sent as Authorization: Bearer when not empty;
  // ca_file: PEM certificates to trust for https (default: the system's).
  HttpClient(const std::string& url, std::string token, std::string ca_file = "");
  // target: the API path and query, e.g. "/v1/demos?limit=10" (the prefix is added).
  HttpReply request(const std::string& method, const std::string& target, const std::string& body = "",
                    const std::string& content_type = "application/json");
  HttpReply upload(const std::string& target, const std::string& path, const std::string& content_type,
                   const UploadProgress& progress = {});
  // Throws ServerError "HTTP 404 not_found: ... (field x)" unless the status is 2xx.
  static const HttpReply& expect_ok(const HttpReply& r);
  const std::string& url() const { return url_; }

 private:
  std::string url_, base_, token_, ca_file_;  // base_: scheme://authority/prefix, without a trailing slash
};

// Percent-encodes a query value or path segment.
std::string url_encode(const std::string& s);

}  // namespace mimic::cli
