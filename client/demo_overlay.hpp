#pragma once
// The demonstration beside an executed trajectory (mimic execute --plot --demo): a hand track
// (.json, with its thumb-index distance) or a trajectory (.csv, demonstration .json), its time
// scaled from first to last sample onto the trajectory's duration.
#include <string>

#include "core/plot/pose_plot.hpp"

namespace mimic::cli {

DemoOverlay load_demo_overlay(const std::string& path, double trajectory_duration);

}  // namespace mimic::cli
