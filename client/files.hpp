#pragma once
// Whole-file reads and all-or-nothing writes (a temporary file renamed into place, so a failed
// command leaves no half-written output behind).
#include <string>

namespace mimic::cli {

std::string read_file(const std::string& path);
void write_file_atomically(const std::string& path, const std::string& content);
bool ends_with(const std::string& s, const std::string& suffix);

}  // namespace mimic::cli
