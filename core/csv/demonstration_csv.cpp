#include "core/csv/demonstration_csv.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/csv/csv.hpp"
#include "core/error.hpp"
#include "core/geometry/rotation.hpp"

namespace mimic {
namespace {

enum Col { T, X, Y, Z, QW, QX, QY, QZ, GRIP, kCols };
constexpr std::array<std::string_view, kCols> kNames = {"t",  "x",  "y",  "z",   "qw",
                                                        "qx", "qy", "qz", "grip"};

using csv::split;
using csv::trim;

std::string at_line(std::size_t n) { return "line " + std::to_string(n); }

}  // namespace

Demonstration read_demonstration_csv(std::istream& in) {
  std::array<int, kCols> index;  // column of each field, -1 when absent
  index.fill(-1);
  std::size_t columns = 0;
  bool layout_known = false;
  Demonstration demo;
  std::string raw;
  std::size_t line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split(line);
    if (!layout_known) {
      layout_known = true;
      columns = fields.size();
      if (!csv::number(fields[0])) {  // a header
        for (std::size_t c = 0; c < fields.size(); ++c) {
          std::size_t k = 0;
          while (k < kCols && kNames[k] != fields[c]) ++k;
          if (k == kCols)
            throw InputError(at_line(line_no), "unknown column '" + std::string(fields[c]) +
                                                   "' (expected t, x, y, z, qw, qx, qy, qz, grip)");
          if (index[k] >= 0)
            throw InputError(at_line(line_no), "column '" + std::string(fields[c]) + "' appears twice");
          index[k] = static_cast<int>(c);
        }
        for (int k : {T, X, Y, Z})
          if (index[static_cast<std::size_t>(k)] < 0)
            throw InputError(at_line(line_no), "the header must name columns t, x, y and z");
        const int quat_cols = (index[QW] >= 0) + (index[QX] >= 0) + (index[QY] >= 0) + (index[QZ] >= 0);
        if (quat_cols != 0 && quat_cols != 4)
          throw InputError(at_line(line_no), "give all of qw, qx, qy, qz or none");
        continue;
      }
      for (int k = 0; k < 4; ++k) index[static_cast<std::size_t>(k)] = k;
      if (columns == 5) index[GRIP] = 4;
      else if (columns == 8 || columns == 9) {
        for (int k = 4; k < 8; ++k) index[static_cast<std::size_t>(k)] = k;
        if (columns == 9) index[GRIP] = 8;
      } else if (columns != 4) {
        throw InputError(at_line(line_no), "has " + std::to_string(columns) +
                                               " columns; expected t,x,y,z[,qw,qx,qy,qz][,grip] "
                                               "(4, 5, 8 or 9 columns) or a header");
      }
    }
    if (fields.size() != columns)
      throw InputError(at_line(line_no), "has " + std::to_string(fields.size()) +
                                             " columns, the first row has " + std::to_string(columns));
    std::array<double, kCols> v{};
    for (std::size_t k = 0; k < kCols; ++k) {
      if (index[k] < 0) continue;
      const std::string_view f = fields[static_cast<std::size_t>(index[k])];
      const auto num = csv::number(f);
      const std::string where = at_line(line_no) + ", column " + std::string(kNames[k]);
      if (!num) throw InputError(where, "'" + std::string(f) + "' is not a number");
      if (!std::isfinite(*num)) throw InputError(where, "must be finite");
      v[k] = *num;
    }
    if (!demo.t.empty() && !(v[T] > demo.t.back()))
      throw InputError(at_line(line_no), "time " + std::string(fields[static_cast<std::size_t>(index[T])]) +
                                             " does not increase");
    // Without orientation columns the gripper is held as a flat hand's (q_d = q_y(pi/2)): pointing
    // down, the Panda's ready pose (robot/tool_frame.hpp). The identity would point it along +x, a
    // pose no joint path keeps within the Panda's ranges over much of the table (docs/cli.md).
    Quat q = gripper_from_hand(Quat::Identity());
    if (index[QW] >= 0) {
      q = Quat(v[QW], v[QX], v[QY], v[QZ]);
      if (std::abs(q.norm() - 1) > 1e-2)
        throw InputError(at_line(line_no), "quaternion (qw, qx, qy, qz) is not of unit length");
      q.normalize();
    }
    if (index[GRIP] >= 0 && (v[GRIP] < 0 || v[GRIP] > 1))
      throw InputError(at_line(line_no) + ", column grip", "must be between 0 (open) and 1 (closed)");
    demo.t.push_back(v[T]);
    demo.position.emplace_back(v[X], v[Y], v[Z]);
    demo.orientation.push_back(q);
    demo.grip.push_back(index[GRIP] >= 0 ? v[GRIP] : 0.0);
  }
  if (demo.t.empty()) throw InputError("demo", "has no samples");
  return demo;
}

Demonstration demonstration_from_csv(std::string_view text) {
  std::istringstream in{std::string(text)};
  return read_demonstration_csv(in);
}

}  // namespace mimic
