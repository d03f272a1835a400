#include "client/cli_values.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace mimic::cli {
namespace {

std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& option, const char* shape) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    std::string_view part(text.data() + start, comma - start);
    double v = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || !std::isfinite(v))
      throw InputError(option, "expected " + std::string(shape) + " (finite numbers), got '" + text + "'");
    out.push_back(v);
    start = comma + 1;
  }
  if (out.size() != count)
    throw InputError(option, "expected " + std::string(shape) + ", got '" + text + "'");
  return out;
}

}  // namespace

Vec3 parse_point(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 3, option, "x,y,z");
  return Vec3(v[0], v[1], v[2]);
}

Quat parse_quaternion(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 4, option, "w,x,y,z");
  const Quat q(v[0], v[1], v[2], v[3]);
  if (q.norm() < 1e-9) throw InputError(option, "the quaternion must not be zero");
  return q.normalized();
}

std::optional<double> parse_grasp_threshold(const std::string& text, const std::string& option) {
  if (text == "auto") return std::nullopt;
  return parse_numbers(text, 1, option, "a number of metres or auto")[0];
}

}  // namespace mimic::cli
