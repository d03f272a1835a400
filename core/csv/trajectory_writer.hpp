#pragma once
// Fast text encodings of a Trajectory for the server's hot path: the same documents as
// to_json(Trajectory) and trajectory_to_csv, written straight into one string instead of through
// a JSON tree. Numbers are written either in full (the shortest form that reads back to the same
// double) or with a fixed number of decimals (trailing zeros dropped): 9 decimals resolve a
// nanometre, a nano-radian and a nanosecond, and take a fraction of the time and space.
#include <string>
#include <string_view>

#include "core/trajectory.hpp"

namespace mimic {

struct NumberFormat {
  int decimals = -1;  // -1: full precision (shortest round-trip); 0..15: fixed decimals
  static NumberFormat full() { return {-1}; }
  static NumberFormat fixed(int d) { return {d}; }
};

// `members`: more of the document's members, written after goal_distance (",\"limits\":...").
void write_trajectory_json(const Trajectory& t, std::string& out, NumberFormat f = NumberFormat::full(),
                           std::string_view members = {});
void write_trajectory_csv(const Trajectory& t, std::string& out, NumberFormat f = NumberFormat::full());
// One number, appended (exposed for tests).
void append_number(std::string& out, double v, NumberFormat f);

}  // namespace mimic
