#pragma once
// The options of a rollout, shared by `mimic rollout` (offline, a skill file) and `mimic
// trajectory` (from mimicd): one set of names, help texts and checks, read into a RolloutRequest
// offline or into the trajectory query the server reads (docs/api.md, the same names).
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "learn/dmp/rollout.hpp"

namespace mimic::cli {

struct RolloutOptions {
  std::string start, goal, start_velocity, start_orientation, goal_orientation;
  std::optional<double> duration, dt, goal_tolerance, max_overtime;
  bool stop_at_tau = false;
};

// --start (required unless start_required is false: `mimic execute --trajectory FILE` needs
// none), --goal (required when goal_required), --start-velocity, --start-orientation,
// --goal-orientation, --duration (or --tau), --dt, --goal-tolerance, --max-overtime, --stop-at-tau.
void add_rollout_options(CLI::App* cmd, RolloutOptions& o, bool goal_required, bool start_required = true);

// Offline: the request, each value checked and an error naming the option.
RolloutRequest rollout_request(const RolloutOptions& o);

// From mimicd: the query parameters after start and goal ("&start_velocity=...&dt=..."), only
// those given; the server checks them and names the parameter.
std::string rollout_query(const RolloutOptions& o);

}  // namespace mimic::cli
