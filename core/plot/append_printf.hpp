#pragma once
// printf-style formatting appended to a string (one line of a CSV log, an SVG element): short
// pieces, at most 255 characters each.
#include <algorithm>
#include <cstdio>
#include <string>

namespace mimic {

template <class... Args>
void append_printf(std::string& out, const char* fmt, Args... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  out.append(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

}  // namespace mimic
