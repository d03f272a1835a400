#pragma once
// Whole-file reads and all-or-nothing writes (a temporary file renamed into place, so a failed
// command leaves no half-written output behind).
#include <nlohmann/json.hpp>
#include <string>

namespace mimic::cli {

std::string read_file(const std::string& path);
// A JSON document from a file; malformed JSON is an InputError naming `field` (the option or
// the path the user gave).
nlohmann::json read_json_file(const std::string& path, const std::string& field);
void write_file_atomically(const std::string& path, const std::string& content);
// A command's output: to stdout when `path` is empty or "-", else written atomically.
void write_output(const std::string& path, const std::string& content);
// The format an output file's name asks for (".csv" -> csv, ".svg" -> svg), else `otherwise`.
std::string format_from_name(const std::string& path, const std::string& otherwise);

}  // namespace mimic::cli
