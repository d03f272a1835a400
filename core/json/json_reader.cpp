#include "core/json/json_reader.hpp"

#include <cmath>

namespace mimic::json_detail {

const Json& member(const Json& obj, const std::string& key, const std::string& path) {
  if (!obj.is_object()) throw InputError(path, "must be an object");
  auto it = obj.find(key);
  if (it == obj.end()) throw InputError(join(path, key), "is required");
  return *it;
}

double number(const Json& j, const std::string& path) {
  if (!j.is_number()) throw InputError(path, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(path, "must be finite");
  return v;
}

int integer(const Json& j, const std::string& path) {
  if (!j.is_number_integer()) throw InputError(path, "must be an integer");
  const auto v = j.get<long long>();
  if (v < INT32_MIN || v > INT32_MAX) throw InputError(path, "is out of range");
  return static_cast<int>(v);
}

bool boolean(const Json& j, const std::string& path) {
  if (!j.is_boolean()) throw InputError(path, "must be true or false");
  return j.get<bool>();
}

std::string string(const Json& j, const std::string& path) {
  if (!j.is_string()) throw InputError(path, "must be a string");
  return j.get<std::string>();
}

const Json& array(const Json& j, const std::string& path, std::size_t expected_size) {
  if (!j.is_array()) throw InputError(path, "must be an array");
  if (expected_size != SIZE_MAX && j.size() != expected_size)
    throw InputError(path, "must have " + std::to_string(expected_size) + " elements, has " +
                               std::to_string(j.size()));
  return j;
}

Vec3 vec3(const Json& j, const std::string& path) {
  const Json& a = array(j, path, 3);
  return Vec3(number(a[0], index(path, 0)), number(a[1], index(path, 1)),
              number(a[2], index(path, 2)));
}

Quat quat_wxyz(const Json& j, const std::string& path) {
  const Json& a = array(j, path, 4);
  Quat q(number(a[0], index(path, 0)), number(a[1], index(path, 1)), number(a[2], index(path, 2)),
         number(a[3], index(path, 3)));
  const double n = q.norm();
  if (n < 1e-9) throw InputError(path, "quaternion (w, x, y, z) must not be zero");
  // Unit quaternions are kept bit for bit, so that documents round-trip exactly.
  if (std::abs(n - 1) > 1e-12) q.normalize();
  return q;
}

std::vector<double> numbers(const Json& j, const std::string& path) {
  const Json& a = array(j, path);
  std::vector<double> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(number(a[i], index(path, i)));
  return out;
}

void check_header(const Json& j, const std::string& kind, int supported_version) {
  if (!j.is_object()) throw InputError("", "a " + kind + " document must be a JSON object");
  const std::string k = string(member(j, "kind", ""), "kind");
  if (k != kind) throw InputError("kind", "expected '" + kind + "', got '" + k + "'");
  const int v = integer(member(j, "schema_version", ""), "schema_version");
  if (v < 1 || v > supported_version)
    throw InputError("schema_version", "version " + std::to_string(v) +
                                           " is not supported (this build reads up to " +
                                           std::to_string(supported_version) + ")");
}

}  // namespace mimic::json_detail
