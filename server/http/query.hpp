#pragma once
// Query strings and path segments: percent-decoding, and typed, validated reads that fail with a
// 400 naming the parameter (finite numbers only, within bounds).
#include <optional>
#include <string>

#include "core/geometry/types.hpp"
#include "server/http/api.hpp"

namespace mimic::server {

// Percent-decodes; '+' means space in a query. Throws ApiError 400 on malformed escapes.
std::string percent_decode(std::string_view s, bool plus_is_space, const std::string& what);
// Splits "a=1&b=2" into decoded pairs; a repeated key is an error.
std::map<std::string, std::string> parse_query(std::string_view query);
// A request target ("/v1/x?a=1") into request.path (decoded, starting with '/') and
// request.query. Throws ApiError 400.
void parse_target(std::string_view target, Request& request);

class QueryReader {
 public:
  explicit QueryReader(const Request& r) : q_(r.query) {}
  bool has(const std::string& name) const { return q_.count(name) > 0; }
  std::optional<std::string> text(const std::string& name) const;
  std::optional<double> number(const std::string& name, double lo, double hi) const;
  std::optional<std::int64_t> integer(const std::string& name, std::int64_t lo, std::int64_t hi) const;
  std::optional<Vec3> point(const std::string& name, double limit) const;
  std::optional<Quat> quaternion(const std::string& name) const;
  std::optional<bool> boolean(const std::string& name) const;

 private:
  const std::map<std::string, std::string>& q_;
};

// A finite number parsed from the whole of `s`, or nullopt.
std::optional<double> parse_finite(std::string_view s);

// The id in path parameter `param` (decimal digits only, >= min); anything else is a 404 "no
// <what> '<text>'": such a resource cannot exist.
std::int64_t path_id(const Request& r, const std::string& param, const std::string& what, std::int64_t min = 1);

}  // namespace mimic::server
