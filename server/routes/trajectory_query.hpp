#pragma once
// What GET /v1/libraries/{lib}/skills/{skill}/trajectory serves for a request, found as that
// route finds it: the version resolved (version=, alias=, else the skill's default alias, else
// the latest), the query read and checked, then the rollout within the robot's limits
// (plan/limited_rollout.hpp: time-scaled where it would break one, or a 422 naming the limit).
// The HTTP route and the gRPC face both call these, so both check and compute a trajectory
// alike (the same bytes of doubles).
#include <cstdint>
#include <memory>
#include <string>

#include "core/trajectory.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/dmp/skill_model.hpp"
#include "plan/limited_rollout.hpp"
#include "server/http/api.hpp"

namespace mimic::server {

class App;

struct PreparedTrajectory {
  RolloutRequest request;
  plan::PlanOptions plan;     // limits=, time_scaling=
  bool joint_space = false;   // space=joint
  std::int64_t version = 0;
  std::string digest;
  std::shared_ptr<const SkillModel> model;
};

// The robot whose limits the server holds trajectories to.
const robot::Robot& served_robot();

// `r`: path parameters lib and skill, the query of the route. Throws ApiError / InputError as
// the route answers them (400 naming the parameter, 404, ...).
PreparedTrajectory prepare_trajectory(App& app, const Request& r);
// The rollout within the server's sample limit and the robot's limits. Throws ApiError 422
// (limit_exceeded, unreachable) naming the limit and its peak, or the first unreachable time.
plan::PlannedTrajectory roll_out(const App& app, const PreparedTrajectory& prepared);

}  // namespace mimic::server
