#pragma once
// A trajectory from mimicd's gRPC face (a grpc://HOST:PORT server): StreamTrajectory, its
// setpoints read as they come and gathered into the Trajectory the simulator executes, so
// `mimic execute --server grpc://...` reports as it does for HTTP or a file (docs/grpc.md).
#include <string>

#include "client/commands/rollout_options.hpp"
#include "client/commands/server/server_options.hpp"
#include "core/trajectory.hpp"

namespace mimic::cli {

inline bool is_grpc_url(const std::string& url) { return url.starts_with("grpc://"); }

struct StreamedTrajectory {
  Trajectory trajectory;
  double time_scale = 1;      // the first setpoint's: how much slower than asked (robot limits)
  std::string binding_limit;  // the limit that set it ("" when none did)
};

// Throws ExitStatus (4: the server refused, naming the field; 5: no server) like the HTTP calls.
StreamedTrajectory stream_trajectory(const ServerOptions& server, const SkillRef& skill, const RolloutOptions& rollout);

}  // namespace mimic::cli
