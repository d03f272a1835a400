#pragma once
// Typed access to JSON fields that reports the field's path on error: the codecs' readers, also
// used wherever another layer reads a JSON document a user gave (params, scenes, requests).
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/geometry/types.hpp"

namespace mimic::json_detail {

using Json = nlohmann::json;

inline std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
inline std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

const Json& member(const Json& obj, const std::string& key, const std::string& path);
double number(const Json& j, const std::string& path);
int integer(const Json& j, const std::string& path);
bool boolean(const Json& j, const std::string& path);
std::string string(const Json& j, const std::string& path);
const Json& array(const Json& j, const std::string& path, std::size_t expected_size = SIZE_MAX);
Vec3 vec3(const Json& j, const std::string& path);
Quat quat_wxyz(const Json& j, const std::string& path);  // normalized; rejects zero norm
std::vector<double> numbers(const Json& j, const std::string& path);

// Checks "kind" and "schema_version" (<= supported).
void check_header(const Json& j, const std::string& kind, int supported_version);

inline Json vec3_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }
inline Json quat_json(const Quat& q) { return Json::array({q.w(), q.x(), q.y(), q.z()}); }

}  // namespace mimic::json_detail
