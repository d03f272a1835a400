#pragma once
// What GET /v1/libraries/{lib}/skills/{skill}/trajectory serves for a request, found as that
// route finds it: the version resolved (version=, alias=, else the skill's default alias, else
// the latest), the query read and checked, then the rollout. The HTTP route and the gRPC face
// both call these, so both check and compute a trajectory alike (the same bytes of doubles).
#include <cstdint>
#include <memory>
#include <string>

#include "core/trajectory.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/dmp/skill_model.hpp"
#include "server/api.hpp"

namespace mimic::server {

class App;

struct PreparedTrajectory {
  RolloutRequest request;
  std::int64_t version = 0;
  std::string digest;
  std::shared_ptr<const SkillModel> model;
};

// `r`: path parameters lib and skill, the query of the route. Throws ApiError / InputError as
// the route answers them (400 naming the parameter, 404, ...).
PreparedTrajectory prepare_trajectory(App& app, const Request& r);
// The rollout, within the server's sample limit.
Trajectory roll_out(const App& app, const PreparedTrajectory& prepared);

}  // namespace mimic::server
