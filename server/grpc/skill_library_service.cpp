#include "server/grpc/skill_library_service.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "core/error.hpp"
#include "core/json/json_text.hpp"
#include "server/grpc/rest_bridge.hpp"
#include "plan/limits_json.hpp"
#include "server/app/upload_sink.hpp"
#include "server/http/query.hpp"
#include "server/routes/served_distribution.hpp"
#include "server/routes/trajectory_query.hpp"

namespace mimic::server {
namespace {

using http::verb;

const char* const kSkill = "/v1/libraries/{lib}/skills/{skill}";

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);  // round-trips every double: the route reads the same value
  return b;
}

std::string vec3(const v1::Vec3& v) { return number(v.x()) + "," + number(v.y()) + "," + number(v.z()); }
std::string quat(const v1::Quaternion& q) { return number(q.w()) + "," + number(q.x()) + "," + number(q.y()) + "," + number(q.z()); }

void set_auth(const grpc::ServerContext& ctx, Request& r) {
  const auto& metadata = ctx.client_metadata();
  if (const auto auth = metadata.find("authorization"); auth != metadata.end())
    r.headers.set(http::field::authorization, std::string(auth->second.data(), auth->second.size()));
}

// The GET .../trajectory request a TrajectoryRequest stands for.
Request trajectory_request(const grpc::ServerContext& ctx, const v1::TrajectoryRequest& t) {
  Request r;
  r.method = verb::get;
  r.path = "/v1/libraries/" + t.lib() + "/skills/" + t.skill() + "/trajectory";
  r.params = {{"lib", t.lib()}, {"skill", t.skill()}};
  auto& q = r.query;
  if (t.has_start()) q["start"] = vec3(t.start());
  if (t.has_goal()) q["goal"] = vec3(t.goal());
  if (t.has_start_velocity()) q["start_velocity"] = vec3(t.start_velocity());
  if (t.has_start_orientation()) q["start_orientation"] = quat(t.start_orientation());
  if (t.has_goal_orientation()) q["goal_orientation"] = quat(t.goal_orientation());
  if (t.version() != 0) q["version"] = std::to_string(t.version());
  if (!t.alias().empty()) q["alias"] = t.alias();
  if (t.has_duration()) q["duration"] = number(t.duration());
  if (t.has_dt()) q["dt"] = number(t.dt());
  if (t.has_goal_tolerance()) q["goal_tolerance"] = number(t.goal_tolerance());
  if (t.has_continue_past_tau()) q["continue_past_tau"] = t.continue_past_tau() ? "true" : "false";
  if (t.has_max_overtime()) q["max_overtime"] = number(t.max_overtime());
  if (t.has_start_time()) q["start_time"] = number(t.start_time());
  if (t.has_segment()) q["segment"] = number(t.segment());
  if (t.has_limits()) q["limits"] = t.limits();
  if (t.has_time_scaling()) q["time_scaling"] = t.time_scaling();
  if (t.has_obstacles()) q["obstacles"] = t.obstacles();
  if (t.has_obstacles_policy()) q["obstacles_policy"] = t.obstacles_policy();
  if (t.has_held_size()) q["held_size"] = t.held_size();
  if (t.has_spread()) q["spread"] = t.spread() ? "1" : "0";
  if (t.via_size() > 0) {  // the query's t,x,y,z[,sigma];... with every double as it was sent
    std::string& via = q["via"];
    for (const v1::ViaPoint& v : t.via()) {
      if (!via.empty()) via += ';';
      via += number(v.t()) + "," + vec3(v.position());
      if (v.has_sigma()) via += "," + number(v.sigma());
    }
  }
  set_auth(ctx, r);
  return r;
}

// In place (the hot path of GetTrajectory: no temporary messages).
void set(v1::Vec3* out, const Vec3& v) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}
void set(v1::Quaternion* out, const Quat& q) {
  out->set_w(q.w());
  out->set_x(q.x());
  out->set_y(q.y());
  out->set_z(q.z());
}

void fill(v1::Setpoint& sp, const TrajectorySample& s) {
  sp.set_t(s.t);
  set(sp.mutable_position(), s.position);
  set(sp.mutable_velocity(), s.velocity);
  set(sp.mutable_acceleration(), s.acceleration);
  set(sp.mutable_orientation(), s.orientation);
  set(sp.mutable_angular_velocity(), s.angular_velocity);
  sp.set_gripper(s.gripper);
}

// A via-point's position is a message field: absent, it would read as the base's origin, which the
// query's text form cannot even say. Refused as the query's via parser refuses a bad point.
void check_via_positions(const v1::TrajectoryRequest& t) {
  for (int k = 0; k < t.via_size(); ++k)
    if (!t.via(k).has_position())
      throw InputError("via", "point " + std::to_string(k + 1) + ": the position is missing");
}

// The trajectory a request asks for, as the HTTP route computes it (spread and via-points too); or
// the status refusing it.
struct Served {
  PreparedTrajectory prepared;
  plan::PlannedTrajectory planned;
  std::vector<SampleSpread> spread;  // with spread
  std::optional<grpc::Status> refused;
  const Trajectory& trajectory() const { return planned.limited.trajectory; }
};
Served serve(App& app, const grpc::ServerContext& ctx, const v1::TrajectoryRequest& t, const char* method_name) {
  const auto started = std::chrono::steady_clock::now();
  Served out;
  Request r = trajectory_request(ctx, t);
  int status = 200;
  if (auto denied = app.check_auth(r)) {
    status = static_cast<int>(denied->status);
    out.refused = grpc_status(*denied);
  } else {
    try {
      check_via_positions(t);
      out.prepared = prepare_trajectory(app, r);
      const DistributionRequest asked = distribution_request(QueryReader(r));
      const auto via = r.query.find("via");
      const ServedDistribution distribution = apply_distribution(app, t.lib(), t.skill(), out.prepared, asked,
                                                                 via == r.query.end() ? "" : via->second);
      out.planned = roll_out(app, out.prepared);
      if (asked.spread) out.spread = spread_of(distribution, out.prepared, out.planned);
    } catch (...) {
      const Response failure = current_failure(r);
      status = static_cast<int>(failure.status);
      out.refused = grpc_status(failure);
    }
  }
  app.metrics().observe(method_name, "GRPC", status, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return out;
}

}  // namespace

grpc::Status SkillLibraryService::call(const Ctx* ctx, verb method, const char* path, const google::protobuf::Message& in,
                                       google::protobuf::Message* out, const std::optional<Json>& body) {
  Bridged b = rest_request(*ctx, method, path, in, body);
  if (b.refused) return *b.refused;
  return answer(app_.handle(b.request), out);
}

grpc::Status SkillLibraryService::document(const Ctx* ctx, const char* path, const google::protobuf::Message& in,
                                           v1::Document* out, const std::map<std::string, std::string>& query) {
  Bridged b = rest_request(*ctx, verb::get, path, in);
  if (b.refused) return *b.refused;
  b.request.query.insert(query.begin(), query.end());
  const Response reply = app_.handle(b.request);
  if (grpc::Status s = grpc_status(reply); !s.ok()) return s;
  out->set_json(reply.body);
  return grpc::Status::OK;
}

// --- libraries ---------------------------------------------------------------------------------

grpc::Status SkillLibraryService::CreateLibrary(Ctx* c, const v1::CreateLibraryRequest* in, v1::Library* out) {
  return call(c, verb::post, "/v1/libraries", *in, out, Json{{"name", in->name()}, {"description", in->description()}});
}
grpc::Status SkillLibraryService::ListLibraries(Ctx* c, const v1::ListLibrariesRequest* in, v1::ListLibrariesResponse* out) {
  return call(c, verb::get, "/v1/libraries", *in, out);
}
grpc::Status SkillLibraryService::GetLibrary(Ctx* c, const v1::LibraryRef* in, v1::Library* out) {
  return call(c, verb::get, "/v1/libraries/{lib}", *in, out);
}
grpc::Status SkillLibraryService::DeleteLibrary(Ctx* c, const v1::LibraryRef* in, v1::Empty*) {
  return call(c, verb::delete_, "/v1/libraries/{lib}", *in, nullptr);
}
grpc::Status SkillLibraryService::ExportLibrary(Ctx* c, const v1::LibraryRef* in, v1::Document* out) {
  return document(c, "/v1/libraries/{lib}/export", *in, out, {});
}
grpc::Status SkillLibraryService::ImportLibrary(Ctx* c, const v1::Document* in, v1::Library* out) {
  Json body;
  try {
    // Nesting limited before the parse: the bridge writes the document out again (a recursive
    // dump), and 200,000 levels overflowed this thread's stack.
    body = parse_json_text(in->json(), "json");
  } catch (const InputError& e) {
    return grpc_status(http::status::bad_request, "invalid_json", "the document " + e.reason(), "json");
  }
  v1::Empty none;
  return call(c, verb::post, "/v1/libraries/import", none, out, body);
}

// --- demos -------------------------------------------------------------------------------------

grpc::Status SkillLibraryService::UploadDemo(Ctx* c, grpc::ServerReader<v1::UploadDemoRequest>* reader, v1::UploadDemoResponse* out) {
  v1::UploadDemoRequest part;
  if (!reader->Read(&part) || !part.has_header())
    return grpc_status(http::status::bad_request, "missing_field", "the first message must be the header (format, name, learn, params)", "header");
  const v1::UploadHeader h = part.header();  // a copy: `part` is read into again below
  Request r;
  r.method = verb::post;
  r.path = "/v1/demos";
  if (!h.format().empty()) r.query["format"] = h.format();
  if (!h.name().empty()) r.query["name"] = h.name();
  if (!h.learn().empty()) r.query["learn"] = h.learn();
  if (h.has_reuse()) r.query["reuse"] = h.reuse() ? "true" : "false";
  for (const auto& [key, value] : h.params()) r.query[key] = value;
  // Bytes of the header's format: the stream's declared type (the HTTP face's rule that a write
  // declares its type stops browsers; a gRPC client is none).
  r.headers.set(http::field::content_type, "application/octet-stream");
  set_auth(*c, r);
  if (h.format().empty())
    return grpc_status(http::status::bad_request, "missing_field", "format (csv, json, archive or bag) is required: a stream has no Content-Type", "format");
  // The HTTP upload's order: the token, the size, the query and the free space, a slot.
  if (auto denied = app_.check_auth(r)) return grpc_status(*denied);
  if (h.size() > app_.config().upload_limit) return grpc_status(UploadSink::too_large(app_));
  if (auto refused = app_.admit_upload(r, h.size())) return grpc_status(*refused);
  struct Slot {
    App& app;
    ~Slot() { app.end_upload(); }
  } slot{app_};
  UploadSink sink(app_, h.size() > 0);
  if (auto refused = sink.open()) return grpc_status(*refused);
  while (reader->Read(&part)) {
    if (c->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "the client cancelled the upload; nothing was stored");
    if (!part.has_chunk())
      return grpc_status(http::status::bad_request, "invalid_field", "only the first message may be a header; then chunks", "header");
    if (auto refused = sink.append(part.chunk().data(), part.chunk().size())) return grpc_status(*refused);
    if (auto refused = sink.too_slow()) return grpc_status(*refused);
  }
  if (c->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "the client cancelled the upload; nothing was stored");
  if (h.size() > 0 && sink.received() != h.size())
    return grpc_status(http::status::bad_request, "invalid_field",
                       "the stream ended after " + std::to_string(sink.received()) + " of the " + std::to_string(h.size()) +
                           " bytes its header announced; nothing was stored",
                       "size");
  sink.hand_to(r);
  return answer(app_.handle(r), out);
}
grpc::Status SkillLibraryService::ListDemos(Ctx* c, const v1::ListDemosRequest* in, v1::ListDemosResponse* out) {
  return call(c, verb::get, "/v1/demos", *in, out);
}
grpc::Status SkillLibraryService::GetDemo(Ctx* c, const v1::DemoRef* in, v1::Demo* out) {
  return call(c, verb::get, "/v1/demos/{id}", *in, out);
}
grpc::Status SkillLibraryService::DeleteDemo(Ctx* c, const v1::DemoRef* in, v1::Empty*) {
  return call(c, verb::delete_, "/v1/demos/{id}", *in, nullptr);
}
grpc::Status SkillLibraryService::GetDemoTrack(Ctx* c, const v1::DemoRef* in, v1::Document* out) {
  return document(c, "/v1/demos/{id}/track", *in, out, {{"format", "json"}});
}

// --- jobs --------------------------------------------------------------------------------------

grpc::Status SkillLibraryService::ListJobs(Ctx* c, const v1::ListJobsRequest* in, v1::ListJobsResponse* out) {
  return call(c, verb::get, "/v1/jobs", *in, out);
}
grpc::Status SkillLibraryService::GetJob(Ctx* c, const v1::JobRef* in, v1::Job* out) {
  return call(c, verb::get, "/v1/jobs/{id}", *in, out);
}
grpc::Status SkillLibraryService::CancelJob(Ctx* c, const v1::JobRef* in, v1::Job* out) {
  return call(c, verb::delete_, "/v1/jobs/{id}", *in, out);
}
grpc::Status SkillLibraryService::WatchJob(Ctx* c, const v1::JobRef* in, grpc::ServerWriter<v1::Job>* writer) {
  // Polls the store as GET /v1/jobs/{id} and GET /v1/demos/{demo} read it (another instance on
  // the same database may be running the job), and sends each change until the job ends.
  std::string last;
  for (;;) {
    v1::Job job;
    if (grpc::Status s = call(c, verb::get, "/v1/jobs/{id}", *in, &job); !s.ok()) return s;
    if (job.kind() == "extract") {
      v1::DemoRef demo_ref;
      demo_ref.set_id(job.demo());
      v1::Demo demo;
      if (call(c, verb::get, "/v1/demos/{id}", demo_ref, &demo).ok()) *job.mutable_progress() = demo.progress();
    }
    const std::string now = job.state() + "|" + job.updated_at() + "|" + job.progress().SerializeAsString();
    if (now != last) {
      if (!writer->Write(job)) return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
      last = now;
    }
    if (job.state() == "done" || job.state() == "failed") return grpc::Status::OK;
    if (stopping_) return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is stopping; watch the job again");
    if (c->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "the client cancelled the watch");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

// --- skills, versions, aliases -----------------------------------------------------------------

grpc::Status SkillLibraryService::ListSkills(Ctx* c, const v1::ListSkillsRequest* in, v1::ListSkillsResponse* out) {
  return call(c, verb::get, "/v1/libraries/{lib}/skills", *in, out);
}
grpc::Status SkillLibraryService::GetSkill(Ctx* c, const v1::SkillRef* in, v1::Skill* out) {
  return call(c, verb::get, kSkill, *in, out);
}
grpc::Status SkillLibraryService::UpdateSkill(Ctx* c, const v1::UpdateSkillRequest* in, v1::Skill* out) {
  Json body = Json::object();
  if (in->has_description()) body["description"] = in->description();
  if (in->replace_tags() || !in->tags().empty()) body["tags"] = Json(std::map<std::string, std::string>(in->tags().begin(), in->tags().end()));
  if (in->has_default_alias()) body["default_alias"] = in->default_alias().empty() ? Json(nullptr) : Json(in->default_alias());
  v1::SkillRef ref;
  ref.set_lib(in->lib());
  ref.set_skill(in->skill());
  return call(c, verb::patch, kSkill, ref, out, body);
}
grpc::Status SkillLibraryService::DeleteSkill(Ctx* c, const v1::SkillRef* in, v1::Empty*) {
  return call(c, verb::delete_, kSkill, *in, nullptr);
}
grpc::Status SkillLibraryService::LearnVersion(Ctx* c, const v1::LearnVersionRequest* in, v1::LearnVersionResponse* out) {
  Json body = Json::object();
  if (in->demos_size() > 0) {  // several (docs/promp.md); demo too is the route's 400 naming demos
    body["demos"] = Json(std::vector<std::int64_t>(in->demos().begin(), in->demos().end()));
    if (in->demo() != 0) body["demo"] = in->demo();
  } else {
    body["demo"] = in->demo();
  }
  if (in->has_exclude_outliers()) body["exclude_outliers"] = in->exclude_outliers();
  if (in->has_params()) {
    std::string params;
    (void)google::protobuf::util::MessageToJsonString(in->params(), &params);
    body["params"] = Json::parse(params);
  }
  v1::SkillRef ref;
  ref.set_lib(in->lib());
  ref.set_skill(in->skill());
  return call(c, verb::post, "/v1/libraries/{lib}/skills/{skill}/versions", ref, out, body);
}
grpc::Status SkillLibraryService::ListVersions(Ctx* c, const v1::ListVersionsRequest* in, v1::ListVersionsResponse* out) {
  return call(c, verb::get, "/v1/libraries/{lib}/skills/{skill}/versions", *in, out);
}
grpc::Status SkillLibraryService::GetVersion(Ctx* c, const v1::VersionRef* in, v1::Version* out) {
  return call(c, verb::get, "/v1/libraries/{lib}/skills/{skill}/versions/{n}", *in, out);
}
grpc::Status SkillLibraryService::UpdateVersion(Ctx* c, const v1::UpdateVersionRequest* in, v1::Version* out) {
  Json body = Json::object();
  if (in->has_description()) body["description"] = in->description();
  if (in->replace_tags() || !in->tags().empty()) body["tags"] = Json(std::map<std::string, std::string>(in->tags().begin(), in->tags().end()));
  if (in->has_archived()) body["archived"] = in->archived();
  v1::VersionRef ref;
  ref.set_lib(in->lib());
  ref.set_skill(in->skill());
  ref.set_n(in->n());
  return call(c, verb::patch, "/v1/libraries/{lib}/skills/{skill}/versions/{n}", ref, out, body);
}
grpc::Status SkillLibraryService::SetAlias(Ctx* c, const v1::SetAliasRequest* in, v1::Alias* out) {
  v1::AliasRef ref;
  ref.set_lib(in->lib());
  ref.set_skill(in->skill());
  ref.set_alias(in->alias());
  return call(c, verb::put, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", ref, out, Json{{"version", in->version()}});
}
grpc::Status SkillLibraryService::GetAlias(Ctx* c, const v1::AliasRef* in, v1::Alias* out) {
  return call(c, verb::get, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", *in, out);
}
grpc::Status SkillLibraryService::DeleteAlias(Ctx* c, const v1::AliasRef* in, v1::Empty*) {
  return call(c, verb::delete_, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", *in, nullptr);
}

// --- trajectories ------------------------------------------------------------------------------

grpc::Status SkillLibraryService::GetTrajectory(Ctx* c, const v1::TrajectoryRequest* in, v1::Trajectory* out) {
  Served served = serve(app_, *c, *in, "/mimic.v1.SkillLibrary/GetTrajectory");
  if (served.refused) return *served.refused;
  const Trajectory& traj = served.trajectory();
  out->set_version(served.prepared.version);
  out->set_digest(served.prepared.digest);
  out->set_reached_goal(traj.reached_goal);
  out->set_goal_distance(traj.goal_distance);
  const plan::PlannedTrajectory& planned = served.planned;
  out->set_time_scale(planned.limited.scale.factor);
  if (planned.limited.scale.binding) out->set_binding_limit(robot::limit_name(*planned.limited.scale.binding));
  out->set_within_limits(planned.limits_applied && planned.limited.feasibility.within_limits());  // (unchecked: false)
  std::string members;
  plan::append_limits_members(members, served_robot(), planned);
  if (planned.avoidance) plan::append_obstacles_members(members, *planned.avoidance, served.prepared.plan.obstacles);
  members[0] = '{';
  members += '}';
  out->set_limits_json(members);
  const int n = static_cast<int>(traj.size());
  out->mutable_t()->Reserve(n);
  out->mutable_gripper()->Reserve(n);
  for (auto* column : {out->mutable_position(), out->mutable_velocity(), out->mutable_acceleration(), out->mutable_angular_velocity()})
    column->Reserve(3 * n);
  out->mutable_orientation()->Reserve(4 * n);
  const auto add3 = [](google::protobuf::RepeatedField<double>* column, const Vec3& v) {
    column->AddAlreadyReserved(v.x());
    column->AddAlreadyReserved(v.y());
    column->AddAlreadyReserved(v.z());
  };
  for (const TrajectorySample& s : traj.samples) {
    out->add_t(s.t);
    add3(out->mutable_position(), s.position);
    add3(out->mutable_velocity(), s.velocity);
    add3(out->mutable_acceleration(), s.acceleration);
    for (const double q : {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()})
      out->mutable_orientation()->AddAlreadyReserved(q);
    add3(out->mutable_angular_velocity(), s.angular_velocity);
    out->add_gripper(s.gripper);
  }
  if (!served.spread.empty()) {
    out->mutable_position_std()->Reserve(3 * n);
    out->mutable_orientation_std()->Reserve(3 * n);
    for (const SampleSpread& s : served.spread) {
      add3(out->mutable_position_std(), s.position_std);
      add3(out->mutable_orientation_std(), s.orientation_std);
    }
  }
  return grpc::Status::OK;
}

grpc::Status SkillLibraryService::StreamTrajectory(Ctx* c, const v1::StreamTrajectoryRequest* in, grpc::ServerWriter<v1::Setpoint>* writer) {
  Served served = serve(app_, *c, in->trajectory(), "/mimic.v1.SkillLibrary/StreamTrajectory");
  if (served.refused) return *served.refused;
  const auto& samples = served.trajectory().samples;
  const auto start = std::chrono::steady_clock::now();
  v1::Setpoint sp;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (in->paced()) {  // sample i leaves at its own time after the first: the controller's clock
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(samples[i].t - samples.front().t)));
      if (stopping_) return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is stopping");
    }
    fill(sp, samples[i]);
    if (i < served.spread.size()) {
      set(sp.mutable_position_std(), served.spread[i].position_std);
      set(sp.mutable_orientation_std(), served.spread[i].orientation_std);
    }
    sp.set_index(static_cast<std::int64_t>(i));
    sp.set_version(served.prepared.version);
    sp.set_last(i + 1 == samples.size());
    if (i == 0) {
      sp.set_time_scale(served.planned.limited.scale.factor);
      if (served.planned.limited.scale.binding) sp.set_binding_limit(robot::limit_name(*served.planned.limited.scale.binding));
    } else if (i == 1) {
      sp.clear_time_scale();
      sp.clear_binding_limit();
    }
    if (sp.last()) {
      sp.set_reached_goal(served.trajectory().reached_goal);
      sp.set_goal_distance(served.trajectory().goal_distance);
    }
    sp.set_sent_unix_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
    if (!writer->Write(sp)) return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
  }
  return grpc::Status::OK;
}

}  // namespace mimic::server
