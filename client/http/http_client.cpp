#include "client/http/http_client.hpp"

#include <curl/curl.h>

#include <cctype>
#include <cstdio>
#include <memory>

namespace mimic::cli {
namespace {

// libcurl's global state, set up once before the first handle (curl_global_init is not
// thread-safe in every release, and a function-local static is).
void ensure_curl() {
  static const bool ready = [] {
    if (curl_global_init(CURL_GLOBAL_DEFAULT) != CURLE_OK) throw ConnectionError("libcurl failed to initialize");
    return true;
  }();
  (void)ready;
}

struct Handle {
  Handle() : easy(curl_easy_init()) {
    if (!easy) throw ConnectionError("libcurl could not make a handle");
  }
  ~Handle() {
    curl_slist_free_all(headers);
    curl_easy_cleanup(easy);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  void header(const std::string& line) { headers = curl_slist_append(headers, line.c_str()); }
  CURL* easy;
  curl_slist* headers = nullptr;
  char error[CURL_ERROR_SIZE] = "";  // lives as long as the handle that writes into it
};

std::size_t append_body(char* data, std::size_t size, std::size_t n, void* out) {
  static_cast<std::string*>(out)->append(data, size * n);
  return size * n;
}

std::size_t read_file(char* buffer, std::size_t size, std::size_t n, void* file) {
  return std::fread(buffer, size, n, static_cast<std::FILE*>(file));
}

int report_progress(void* callback, curl_off_t, curl_off_t, curl_off_t total, curl_off_t sent) {
  (*static_cast<const UploadProgress*>(callback))(static_cast<std::uint64_t>(sent), static_cast<std::uint64_t>(total));
  return 0;
}

}  // namespace

nlohmann::json HttpReply::json() const {
  try {
    return nlohmann::json::parse(body);
  } catch (const nlohmann::json::exception&) {
    throw ServerError("the server's answer is not JSON (HTTP " + std::to_string(status) + ")", status);
  }
}

HttpClient::HttpClient(const std::string& url, std::string token, std::string ca_file)
    : url_(url), token_(std::move(token)), ca_file_(std::move(ca_file)) {
  const auto scheme_end = url.find("://");
  const std::string scheme = scheme_end == std::string::npos ? "" : url.substr(0, scheme_end);
  if (scheme != "http" && scheme != "https")
    throw std::runtime_error("--server must be an http:// or https:// URL, got '" + url + "'");
  const std::string rest = url.substr(scheme_end + 3);
  if (rest.empty() || rest[0] == '/' || rest[0] == ':') throw std::runtime_error("--server has no host: '" + url + "'");
  if (rest.find_first_of("?#") != std::string::npos)
    throw std::runtime_error("--server must not have a query or fragment: '" + url + "'");
  base_ = url;
  while (base_.ends_with("/")) base_.pop_back();
}

namespace {

HttpReply perform(Handle& h, const std::string& url, const std::string& server, const std::string& ca_file) {
  HttpReply r;
  curl_easy_setopt(h.easy, CURLOPT_URL, url.c_str());
  curl_easy_setopt(h.easy, CURLOPT_HTTPHEADER, h.headers);
  curl_easy_setopt(h.easy, CURLOPT_USERAGENT, "mimic");
  curl_easy_setopt(h.easy, CURLOPT_WRITEFUNCTION, append_body);
  curl_easy_setopt(h.easy, CURLOPT_WRITEDATA, &r.body);
  curl_easy_setopt(h.easy, CURLOPT_ERRORBUFFER, h.error);
  curl_easy_setopt(h.easy, CURLOPT_NOSIGNAL, 1L);
  if (!ca_file.empty()) curl_easy_setopt(h.easy, CURLOPT_CAINFO, ca_file.c_str());
  curl_easy_setopt(h.easy, CURLOPT_CONNECTTIMEOUT, 30L);
  // No total timeout (a long upload or trajectory is fine), but a stalled transfer ends: under
  // 1 byte/s for 10 minutes.
  curl_easy_setopt(h.easy, CURLOPT_LOW_SPEED_LIMIT, 1L);
  curl_easy_setopt(h.easy, CURLOPT_LOW_SPEED_TIME, 600L);
  const CURLcode rc = curl_easy_perform(h.easy);
  const std::string why = h.error[0] ? h.error : curl_easy_strerror(rc);
  // A URL curl cannot read is the user's input, not an absent server.
  if (rc == CURLE_URL_MALFORMAT || rc == CURLE_UNSUPPORTED_PROTOCOL)
    throw std::runtime_error("--server: '" + server + "' is not a usable URL: " + why);
  if (rc != CURLE_OK) throw ConnectionError("cannot reach mimicd at " + server + ": " + why);
  long status = 0;
  curl_easy_getinfo(h.easy, CURLINFO_RESPONSE_CODE, &status);
  r.status = static_cast<int>(status);
  const char* type = nullptr;
  curl_easy_getinfo(h.easy, CURLINFO_CONTENT_TYPE, &type);
  if (type) r.content_type = type;
  // The final response's headers (X-Mimic-Time-Scale and the like).
  for (curl_header* prev = nullptr; (prev = curl_easy_nextheader(h.easy, CURLH_HEADER, -1, prev));) {
    std::string name = prev->name;
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    r.headers[name] = prev->value;
  }
  return r;
}

}  // namespace

HttpReply HttpClient::request(const std::string& method, const std::string& target, const std::string& body,
                              const std::string& content_type) {
  ensure_curl();
  Handle h;
  if (!token_.empty()) h.header("Authorization: Bearer " + token_);
  if (method == "HEAD") {
    curl_easy_setopt(h.easy, CURLOPT_NOBODY, 1L);
  } else if (method != "GET") {
    curl_easy_setopt(h.easy, CURLOPT_CUSTOMREQUEST, method.c_str());
  }
  const bool with_body = method == "POST" || method == "PUT" || method == "PATCH";
  if (!body.empty() && !with_body) throw std::logic_error("HttpClient: a " + method + " request has no body");
  if (with_body) {
    h.header("Content-Type: " + content_type);
    curl_easy_setopt(h.easy, CURLOPT_POSTFIELDS, body.data());
    curl_easy_setopt(h.easy, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  }
  return perform(h, base_ + target, url_, ca_file_);
}

HttpReply HttpClient::upload(const std::string& target, const std::string& path, const std::string& content_type,
                             const UploadProgress& progress) {
  ensure_curl();
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw std::runtime_error("cannot read " + path);
  std::fseek(file.get(), 0, SEEK_END);
  const long size = std::ftell(file.get());
  std::fseek(file.get(), 0, SEEK_SET);
  if (size < 0) throw std::runtime_error("cannot read " + path);
  Handle h;
  if (!token_.empty()) h.header("Authorization: Bearer " + token_);
  h.header("Content-Type: " + content_type);
  h.header("Expect:");  // the body follows at once: no wait for a 100 Continue
  curl_easy_setopt(h.easy, CURLOPT_POST, 1L);
  curl_easy_setopt(h.easy, CURLOPT_READFUNCTION, read_file);
  curl_easy_setopt(h.easy, CURLOPT_READDATA, file.get());
  curl_easy_setopt(h.easy, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(size));
  if (progress) {
    curl_easy_setopt(h.easy, CURLOPT_NOPROGRESS, 0L);
    curl_easy_setopt(h.easy, CURLOPT_XFERINFOFUNCTION, report_progress);
    curl_easy_setopt(h.easy, CURLOPT_XFERINFODATA, &progress);
  }
  return perform(h, base_ + target, url_, ca_file_);
}

const HttpReply& HttpClient::expect_ok(const HttpReply& r) {
  if (r.status >= 200 && r.status < 300) return r;
  std::string line = "HTTP " + std::to_string(r.status);
  try {
    const auto e = nlohmann::json::parse(r.body);  // an RFC 9457 problem with code and field
    line += " " + e.at("code").get<std::string>() + ": " + e.at("detail").get<std::string>();
    if (e.contains("field") && e["field"].is_string()) line += " (field " + e["field"].get<std::string>() + ")";
  } catch (const std::exception&) {
    line += ": " + r.body.substr(0, 200);
  }
  throw ServerError(line, r.status);
}

std::string url_encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == ',') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace mimic::cli
