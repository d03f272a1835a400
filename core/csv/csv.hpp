#pragma once
// The CSV cell rules every reader shares (demonstration and trajectory CSV): a line splits at
// commas, cells and lines are trimmed of blanks (and a Windows '\r'), a number is one whole
// cell parsed as a double (an optional leading '+').
#include <optional>
#include <string_view>
#include <vector>

namespace mimic::csv {

std::string_view trim(std::string_view s);
std::vector<std::string_view> split(std::string_view line);
std::optional<double> number(std::string_view cell);

}  // namespace mimic::csv
