#pragma once
// A small blocking HTTP/1.1 client (Boost.Beast) for the mimic CLI: one connection per command,
// JSON requests, streamed file uploads, and server errors turned into one readable line.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace mimic::cli {

struct HttpReply {
  int status = 0;
  std::string content_type;
  std::string body;
  nlohmann::json json() const;
};

class ServerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HttpClient {
 public:
  // url: http://HOST[:PORT]; token: sent as Authorization: Bearer when not empty.
  HttpClient(const std::string& url, std::string token);
  HttpReply request(const std::string& method, const std::string& target, const std::string& body = "",
                    const std::string& content_type = "application/json");
  HttpReply upload(const std::string& target, const std::string& path, const std::string& content_type);
  // Throws ServerError "HTTP 404 not_found: ... (field x)" unless the status is 2xx.
  static const HttpReply& expect_ok(const HttpReply& r);
  const std::string& url() const { return url_; }

 private:
  std::string url_, host_, port_, token_;
};

// Percent-encodes a query value or path segment.
std::string url_encode(const std::string& s);

}  // namespace mimic::cli
