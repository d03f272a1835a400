#include "server/http/query.hpp"

#include <charconv>
#include <cmath>
#include <vector>

namespace mimic::server {
namespace {

ApiError bad(const std::string& field, const std::string& message) {
  return ApiError(http::status::bad_request, "invalid_parameter", message, field);
}

std::string fmt(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<double> numbers(const std::string& name, const std::string& text, std::size_t count, const char* shape) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const auto v = parse_finite(std::string_view(text).substr(start, comma - start));
    if (!v) throw bad(name, name + " must be " + shape + " with finite numbers, got '" + text + "'");
    out.push_back(*v);
    start = comma + 1;
  }
  if (out.size() != count) throw bad(name, name + " must be " + shape + ", got '" + text + "'");
  return out;
}

}  // namespace

std::optional<double> parse_finite(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::int64_t path_id(const Request& r, const std::string& param, const std::string& what, std::int64_t min) {
  const std::string& s = r.param(param);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < min)
    throw ApiError(http::status::not_found, "not_found", "no " + what + " '" + s + "'", param);
  return v;
}

std::string percent_decode(std::string_view s, bool plus_is_space, const std::string& what) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '%') {
      auto hex = [](char h) -> int {
        if (h >= '0' && h <= '9') return h - '0';
        if (h >= 'a' && h <= 'f') return h - 'a' + 10;
        if (h >= 'A' && h <= 'F') return h - 'A' + 10;
        return -1;
      };
      if (i + 2 >= s.size() || hex(s[i + 1]) < 0 || hex(s[i + 2]) < 0)
        throw ApiError(http::status::bad_request, "bad_request", "malformed percent-escape in " + what);
      const char decoded = static_cast<char>(hex(s[i + 1]) * 16 + hex(s[i + 2]));
      if (decoded == '\0') throw ApiError(http::status::bad_request, "bad_request", "NUL byte in " + what);
      out += decoded;
      i += 2;
    } else if (c == '+' && plus_is_space) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

void parse_target(std::string_view target, Request& request) {
  const auto q = target.find('?');
  request.path = percent_decode(target.substr(0, q), false, "the path");
  if (request.path.empty() || request.path.front() != '/')
    throw ApiError(http::status::bad_request, "bad_request", "the path must start with /");
  if (q != std::string_view::npos) request.query = parse_query(target.substr(q + 1));
}

std::map<std::string, std::string> parse_query(std::string_view query) {
  std::map<std::string, std::string> out;
  std::size_t start = 0;
  while (start < query.size()) {
    std::size_t amp = query.find('&', start);
    if (amp == std::string_view::npos) amp = query.size();
    const std::string_view pair = query.substr(start, amp - start);
    start = amp + 1;
    if (pair.empty()) continue;
    const std::size_t eq = pair.find('=');
    const std::string key = percent_decode(pair.substr(0, eq), true, "the query");
    const std::string value = eq == std::string_view::npos ? "" : percent_decode(pair.substr(eq + 1), true, "the query");
    if (!out.emplace(key, value).second) throw bad(key, "query parameter " + key + " is given twice");
  }
  return out;
}

std::optional<std::string> QueryReader::text(const std::string& name) const {
  auto it = q_.find(name);
  if (it == q_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> QueryReader::number(const std::string& name, double lo, double hi) const {
  auto t = text(name);
  if (!t) return std::nullopt;
  const auto v = parse_finite(*t);
  if (!v) throw bad(name, name + " must be a finite number, got '" + *t + "'");
  if (*v < lo || *v > hi) throw bad(name, name + " must be between " + fmt(lo) + " and " + fmt(hi) + ", got " + *t);
  return v;
}

std::optional<std::int64_t> QueryReader::integer(const std::string& name, std::int64_t lo, std::int64_t hi) const {
  auto t = text(name);
  if (!t) return std::nullopt;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(t->data(), t->data() + t->size(), v);
  if (t->empty() || ec != std::errc() || end != t->data() + t->size())
    throw bad(name, name + " must be an integer, got '" + *t + "'");
  if (v < lo || v > hi)
    throw bad(name, name + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + *t);
  return v;
}

std::optional<Vec3> QueryReader::point(const std::string& name, double limit) const {
  auto t = text(name);
  if (!t) return std::nullopt;
  const auto v = numbers(name, *t, 3, "x,y,z");
  for (double c : v)
    if (std::abs(c) > limit) throw bad(name, name + " coordinates must be within " + fmt(limit) + " m");
  return Vec3(v[0], v[1], v[2]);
}

std::optional<Quat> QueryReader::quaternion(const std::string& name) const {
  auto t = text(name);
  if (!t) return std::nullopt;
  const auto v = numbers(name, *t, 4, "w,x,y,z");
  const Quat q(v[0], v[1], v[2], v[3]);
  if (q.norm() < 1e-9) throw bad(name, name + " must not be the zero quaternion");
  return q.normalized();
}

std::optional<bool> QueryReader::boolean(const std::string& name) const {
  auto t = text(name);
  if (!t) return std::nullopt;
  if (*t == "true" || *t == "1") return true;
  if (*t == "false" || *t == "0") return false;
  throw bad(name, name + " must be true or false, got '" + *t + "'");
}

}  // namespace mimic::server
