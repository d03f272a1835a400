#include "client/commands/server/grpc_trajectory.hpp"

#include <grpcpp/grpcpp.h>

#include "client/cli_values.hpp"
#include "client/commands/commands.hpp"
#include "core/error.hpp"
#include "mimic/v1/skill_library.grpc.pb.h"
#include "schema/proto_values.hpp"

namespace mimic::cli {
namespace {

v1::Vec3 vec(const Vec3& p) { return v1::make_vec3(p.x(), p.y(), p.z()); }
v1::Quaternion quat(const Quat& q) { return v1::make_quaternion(q.w(), q.x(), q.y(), q.z()); }

// The failure's one line: the status, its message, and the field the server named.
std::string describe(const grpc::Status& s) {
  std::string field;
  v1::RpcStatus details;
  v1::Problem problem;
  if (details.ParseFromString(s.error_details()) && details.details_size() > 0 && details.details(0).UnpackTo(&problem) &&
      !problem.field().empty())
    field = " (" + problem.field() + ")";
  return s.error_message() + field;
}

}  // namespace

StreamedTrajectory stream_trajectory(const ServerOptions& server, const SkillRef& skill, const RolloutOptions& o) {
  const std::string target = server.url.substr(std::string("grpc://").size());
  if (target.empty() || target.find('/') != std::string::npos)
    throw InputError("--server", "a gRPC server is grpc://HOST:PORT");
  v1::StreamTrajectoryRequest req;
  v1::TrajectoryRequest& t = *req.mutable_trajectory();
  t.set_lib(skill.library);
  t.set_skill(skill.skill);
  if (!skill.version.empty()) t.set_version(version_number(skill));
  if (!skill.alias.empty()) t.set_alias(skill.alias);
  *t.mutable_start() = vec(parse_point(o.start, "--start"));
  *t.mutable_goal() = vec(parse_point(o.goal, "--goal"));
  if (!o.start_velocity.empty()) *t.mutable_start_velocity() = vec(parse_point(o.start_velocity, "--start-velocity"));
  if (!o.start_orientation.empty()) *t.mutable_start_orientation() = quat(parse_quaternion(o.start_orientation, "--start-orientation"));
  if (!o.goal_orientation.empty()) *t.mutable_goal_orientation() = quat(parse_quaternion(o.goal_orientation, "--goal-orientation"));
  if (o.duration) t.set_duration(*o.duration);
  if (o.dt) t.set_dt(*o.dt);
  if (o.goal_tolerance) t.set_goal_tolerance(*o.goal_tolerance);
  if (o.max_overtime) t.set_max_overtime(*o.max_overtime);
  if (o.start_time) t.set_start_time(*o.start_time);
  if (o.segment) t.set_segment(*o.segment);
  if (o.stop_at_tau) t.set_continue_past_tau(false);
  if (!o.limits.empty()) t.set_limits(o.limits);
  if (!o.time_scaling.empty()) t.set_time_scaling(o.time_scaling);
  if (!o.space.empty() && o.space != "cartesian") throw InputError("--space", "the gRPC stream serves Cartesian setpoints");
  auto stub = v1::SkillLibrary::NewStub(grpc::CreateChannel(target, grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  if (!server.token.empty()) ctx.AddMetadata("authorization", "Bearer " + server.token);
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto reader = stub->StreamTrajectory(&ctx, req);
  StreamedTrajectory out;
  Trajectory& traj = out.trajectory;
  v1::Setpoint sp;
  while (reader->Read(&sp)) {
    if (sp.index() == 0) {
      out.time_scale = sp.time_scale();
      out.binding_limit = sp.binding_limit();
    }
    TrajectorySample s;
    s.t = sp.t();
    s.position = {sp.position().x(), sp.position().y(), sp.position().z()};
    s.velocity = {sp.velocity().x(), sp.velocity().y(), sp.velocity().z()};
    s.acceleration = {sp.acceleration().x(), sp.acceleration().y(), sp.acceleration().z()};
    s.orientation = Quat(sp.orientation().w(), sp.orientation().x(), sp.orientation().y(), sp.orientation().z());
    s.angular_velocity = {sp.angular_velocity().x(), sp.angular_velocity().y(), sp.angular_velocity().z()};
    s.gripper = sp.gripper();
    traj.samples.push_back(s);
  }
  const grpc::Status status = reader->Finish();
  if (status.error_code() == grpc::StatusCode::UNAVAILABLE || status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED)
    throw ExitStatus{kExitNoServer, "cannot reach " + server.url + ": " + status.error_message()};
  if (!status.ok()) throw ExitStatus{kExitServerRefused, server.url + ": " + describe(status)};
  if (traj.samples.empty() || !sp.last()) throw ExitStatus{kExitServerRefused, server.url + ": the stream ended before its last setpoint"};
  traj.reached_goal = sp.reached_goal();
  traj.goal_distance = sp.goal_distance();
  return out;
}

}  // namespace mimic::cli
