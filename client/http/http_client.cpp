#include "client/http/http_client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

namespace mimic::cli {
namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

nlohmann::json HttpReply::json() const {
  try {
    return nlohmann::json::parse(body);
  } catch (const nlohmann::json::exception&) {
    throw ServerError("the server's answer is not JSON (HTTP " + std::to_string(status) + ")");
  }
}

HttpClient::HttpClient(const std::string& url, std::string token) : url_(url), token_(std::move(token)) {
  const std::string prefix = "http://";
  if (url.rfind(prefix, 0) != 0) throw std::runtime_error("--server must be an http:// URL, got '" + url + "'");
  std::string rest = url.substr(prefix.size());
  if (const auto slash = rest.find('/'); slash != std::string::npos) rest = rest.substr(0, slash);
  const auto colon = rest.rfind(':');
  host_ = colon == std::string::npos ? rest : rest.substr(0, colon);
  port_ = colon == std::string::npos ? "80" : rest.substr(colon + 1);
  if (host_.empty()) throw std::runtime_error("--server has no host: '" + url + "'");
}

namespace {

template <class Body>
HttpReply exchange(const std::string& host, const std::string& port, const std::string& url,
                   http::request<Body>& req) {
  try {
    net::io_context ioc;
    tcp::resolver resolver(ioc);
    beast::tcp_stream stream(ioc);
    stream.expires_after(std::chrono::seconds(30));
    stream.connect(resolver.resolve(host, port));
    stream.expires_never();
    http::write(stream, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(1ull << 32);
    stream.expires_after(std::chrono::minutes(10));
    http::read(stream, buffer, parser);
    beast::error_code ec;
    stream.socket().shutdown(tcp::socket::shutdown_both, ec);
    HttpReply r;
    r.status = static_cast<int>(parser.get().result_int());
    r.content_type = std::string(parser.get()[http::field::content_type]);
    r.body = std::move(parser.get().body());
    return r;
  } catch (const beast::system_error& e) {
    throw ServerError("cannot reach mimicd at " + url + ": " + e.code().message());
  }
}

}  // namespace

HttpReply HttpClient::request(const std::string& method, const std::string& target, const std::string& body,
                              const std::string& content_type) {
  http::request<http::string_body> req{http::string_to_verb(method), target, 11};
  req.set(http::field::host, host_);
  req.set(http::field::user_agent, "mimic");
  if (!token_.empty()) req.set(http::field::authorization, "Bearer " + token_);
  if (!body.empty()) {
    req.set(http::field::content_type, content_type);
    req.body() = body;
  }
  req.prepare_payload();
  return exchange(host_, port_, url_, req);
}

HttpReply HttpClient::upload(const std::string& target, const std::string& path, const std::string& content_type) {
  http::request<http::file_body> req{http::verb::post, target, 11};
  req.set(http::field::host, host_);
  req.set(http::field::user_agent, "mimic");
  req.set(http::field::content_type, content_type);
  if (!token_.empty()) req.set(http::field::authorization, "Bearer " + token_);
  beast::error_code ec;
  req.body().open(path.c_str(), beast::file_mode::scan, ec);
  if (ec) throw std::runtime_error("cannot read " + path + ": " + ec.message());
  req.prepare_payload();
  return exchange(host_, port_, url_, req);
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
  throw ServerError(line);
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
