#pragma once
// What `mimic execute` writes: the run's log as CSV, its report as JSON, and the paper's Fig. 5
// panels (desired vs actual X, Y, Z, yaw, pitch, roll, gripper) as one SVG.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "sim/execution.hpp"

namespace mimic::sim {

std::string execution_log_csv(const std::vector<ExecutionSample>& log);
nlohmann::json execution_report_json(const ExecutionReport& r);
std::string execution_plot_svg(const std::vector<ExecutionSample>& log, const std::string& title);

}  // namespace mimic::sim
