#pragma once
// Fast text encodings of a Trajectory for the server's hot path: the same documents as
// to_json(Trajectory) and trajectory_to_csv, written with std::to_chars (shortest round-trip
// form of every double) straight into one string instead of through a JSON tree.
#include <string>

#include "core/trajectory.hpp"

namespace mimic {

void write_trajectory_json(const Trajectory& t, std::string& out);
void write_trajectory_csv(const Trajectory& t, std::string& out);

}  // namespace mimic
