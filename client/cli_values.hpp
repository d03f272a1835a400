#pragma once
// Parsing command-line values: "x,y,z" points and "w,x,y,z" quaternions, with errors that name
// the option.
#include <optional>
#include <string>

#include "core/geometry/types.hpp"

namespace mimic::cli {

Vec3 parse_point(const std::string& text, const std::string& option);
Quat parse_quaternion(const std::string& text, const std::string& option);
// A grasp threshold: "auto" (nullopt) or metres.
std::optional<double> parse_grasp_threshold(const std::string& text, const std::string& option);

}  // namespace mimic::cli
