#pragma once
// JSON text from outside (a request body, an uploaded document, a recording's mimic.json) to a
// document, held to a nesting limit before the parser builds anything: nlohmann's parser is
// iterative, but dump(), copies and comparisons recurse, so a 400 KB "[[[[..." that parses
// overflows a thread's stack the first time the document is written out (docs/reliability.md#hostile-input).
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace mimic {

// Deeper than any document Mimic reads or writes (a library export nests about a dozen levels).
constexpr std::size_t kMaxJsonDepth = 64;

// The deepest nesting of arrays and objects in `text`, brackets inside strings not counted;
// stops counting (and returns) once past `stop_after`.
std::size_t json_depth(std::string_view text, std::size_t stop_after = SIZE_MAX);

// Parses `text`; throws InputError(field, ...) when it nests deeper than `max_depth`, is not
// JSON, or holds a number past double's range (1e400).
nlohmann::json parse_json_text(std::string_view text, const std::string& field, std::size_t max_depth = kMaxJsonDepth);

// Serializes JSON that may carry bytes from outside (an echoed query value, a demo name):
// invalid UTF-8 is replaced, never thrown on.
inline std::string dump_json(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace mimic
