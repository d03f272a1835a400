#pragma once
// A trajectory from mimicd's gRPC face (a grpc://HOST:PORT server): StreamTrajectory, its
// setpoints read as they come and gathered into the Trajectory the simulator executes, so
// `mimic execute --server grpc://...` reports as it does for HTTP or a file (docs/grpc.md).
#include <string>

#include "client/commands/rollout_options.hpp"
#include "client/commands/server_options.hpp"
#include "core/trajectory.hpp"

namespace mimic::cli {

inline bool is_grpc_url(const std::string& url) { return url.starts_with("grpc://"); }

// Throws ExitStatus (4: the server refused, naming the field; 5: no server) like the HTTP calls.
Trajectory stream_trajectory(const ServerOptions& server, const SkillRef& skill, const RolloutOptions& rollout);

}  // namespace mimic::cli
