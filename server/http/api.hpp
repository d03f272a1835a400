#pragma once
// The request and response types every route handler sees, and ApiError: a failure with its
// HTTP status, a stable machine-readable code, a message and the field at fault. It becomes an
// RFC 9457 problem document (application/problem+json): type, title, status, detail, with code
// and field as extensions (docs/api.md#errors).
#include <boost/beast/http.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/json/json_text.hpp"

namespace mimic::server {

namespace http = boost::beast::http;
using Json = nlohmann::json;

struct Request {
  http::verb method = http::verb::get;
  std::string path;                          // decoded, without the query
  std::map<std::string, std::string> query;  // decoded
  std::map<std::string, std::string> params;  // path parameters: {lib}, {skill}, ...
  http::fields headers;
  std::string body;                          // JSON requests
  std::optional<std::string> upload_path;    // streamed uploads: the file the body went to
  std::size_t upload_size = 0;
  std::string header(http::field f) const { return std::string(headers[f]); }
  const std::string& param(const std::string& name) const { return params.at(name); }
};

struct Response {
  http::status status = http::status::ok;
  std::string content_type = "application/json";
  std::string body;
  std::map<std::string, std::string> headers;
};

class ApiError : public std::runtime_error {
 public:
  ApiError(http::status status, std::string code, const std::string& message, std::string field = "")
      : std::runtime_error(message), status_(status), code_(std::move(code)), field_(std::move(field)) {}
  http::status status() const { return status_; }
  const std::string& code() const { return code_; }
  const std::string& field() const { return field_; }

 private:
  http::status status_;
  std::string code_;
  std::string field_;
};

inline Response json_response(http::status status, const Json& body) {
  return {status, "application/json", dump_json(body) + "\n", {}};
}

// An HTTP error reply: the problem's type is urn:mimic:problem:<code> (a name, not a page to
// fetch), its title the status' reason phrase, its detail the message.
inline Response error_response(http::status status, const std::string& code, const std::string& message,
                               const std::string& field = "") {
  Json p = {{"type", "urn:mimic:problem:" + code},
            {"title", std::string(http::obsolete_reason(status))},
            {"status", static_cast<int>(status)},
            {"detail", message},
            {"code", code}};
  p["field"] = field.empty() ? Json(nullptr) : Json(field);
  return {status, "application/problem+json", dump_json(p) + "\n", {}};
}

}  // namespace mimic::server
