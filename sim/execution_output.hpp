#pragma once
// What `mimic execute` writes: the run's log as CSV, its report as JSON, and the paper's Fig. 5
// panels (desired vs actual X, Y, Z, yaw, pitch, roll, gripper; with a demonstration, it too,
// and its thumb-index distance) as one SVG (core/plot/pose_plot.hpp).
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/plot/pose_plot.hpp"
#include "sim/execution.hpp"

namespace mimic::sim {

std::string execution_log_csv(const std::vector<ExecutionSample>& log);
nlohmann::json execution_report_json(const ExecutionReport& r);
std::string execution_plot_svg(const std::vector<ExecutionSample>& log, const std::string& title,
                               const DemoOverlay* demo = nullptr);

}  // namespace mimic::sim
