#pragma once
// schema/openapi.yaml as JSON, converted at build time (scripts/yaml_to_cpp.py).
#include <string_view>

namespace mimic::server {
std::string_view openapi_json();
}
