#pragma once
// How often `what` occurs in `text` (the SVG plot tests count polylines and points).
#include <string>

namespace mimic::fixtures {

inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace mimic::fixtures
