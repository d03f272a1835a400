// Trajectories for new start/goal poses: GET one, POST a batch.
#include <charconv>
#include <cstdlib>
#include <limits>
#include <set>

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/json/json_obstacle.hpp"
#include "core/json/json_reader.hpp"
#include "core/plot/pose_plot.hpp"
#include "core/csv/trajectory_writer.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/features/demonstration_from.hpp"
#include "plan/joint_trajectory.hpp"
#include "plan/limits_json.hpp"
#include "server/data/plan_memo.hpp"
#include "server/http/caching.hpp"
#include "server/http/negotiation.hpp"
#include "server/http/query.hpp"
#include "server/routes/routes.hpp"
#include "server/routes/served_distribution.hpp"
#include "server/routes/trajectory_query.hpp"

namespace mimic::server {
namespace {

constexpr double kWorkspace = RolloutRequest::kMaxCoordinate;  // the rollout's own bound, as a 400 here

struct Resolved {
  std::int64_t version = 0;
  std::string digest;
  std::shared_ptr<const SkillModel> model;
};

Resolved resolve(App& app, const std::string& lib, const std::string& skill, std::optional<std::int64_t> version,
                 const std::optional<std::string>& alias) {
  require_name(lib, "library");
  require_name(skill, "skill");
  if (version && alias)
    throw ApiError(http::status::bad_request, "invalid_parameter", "give version or alias, not both", "alias");
  if (alias) require_name(*alias, "alias");
  const auto [n, digest] = app.store().resolve_version(lib, skill, version, alias);
  // Versions are immutable and content-addressed: the digest finds the compiled model, and the
  // skill document is read only the first time.
  auto model = app.skill_models().get(digest, [&, number = n] {
    return SkillModel(skill_from_json(Json::parse(app.store().version(lib, skill, number).skill_json)));
  });
  return {n, digest, std::move(model)};
}

// The most samples a request may produce (the rollout may run up to (1 + max_overtime) x duration).
double samples_asked(const RolloutRequest& req, const SkillModel& model) {
  const double tau = req.duration.value_or(model.skill().tau);
  const double span = req.continue_past_tau ? tau * (1 + req.max_overtime) : tau;
  return span / req.dt + 1;
}

// The samples a request asks for, checked against the server's limit before any work.
void check_size(const App& app, const RolloutRequest& req, const SkillModel& model) {
  if (samples_asked(req, model) > static_cast<double>(app.config().max_trajectory_samples))
    throw ApiError(http::status::bad_request, "too_many_samples",
                   "duration / dt asks for more than " + std::to_string(app.config().max_trajectory_samples) +
                       " samples (the rollout may run up to (1 + max_overtime) x duration); raise dt",
                   "dt");
}

RolloutRequest request_from_query(const Request& r) {
  QueryReader q(r);
  RolloutRequest req;
  req.start = q.point("start", kWorkspace);
  req.goal = q.point("goal", kWorkspace);
  if (!req.start) throw ApiError(http::status::bad_request, "missing_parameter", "start=x,y,z is required", "start");
  if (!req.goal) throw ApiError(http::status::bad_request, "missing_parameter", "goal=x,y,z is required", "goal");
  req.start_velocity = q.point("start_velocity", std::numeric_limits<double>::max());  // its bound: the rollout's 422
  req.start_orientation = q.quaternion("start_orientation");
  req.goal_orientation = q.quaternion("goal_orientation");
  // tau: ROS dmp's name for the duration.
  if (q.has("duration") && q.has("tau"))
    throw ApiError(http::status::bad_request, "invalid_parameter", "give duration or tau (the same), not both", "tau");
  req.duration = q.number(q.has("tau") ? "tau" : "duration", 0.01, 3600);
  req.dt = q.number("dt", 1e-4, 10).value_or(0.01);
  req.goal_tolerance = q.number("goal_tolerance", 1e-6, 1).value_or(req.goal_tolerance);
  req.continue_past_tau = q.boolean("continue_past_tau").value_or(true);
  req.max_overtime = q.number("max_overtime", 0, 2).value_or(req.max_overtime);
  req.start_time = q.number("start_time", 0, 3600).value_or(0);  // below the duration: the rollout's 422
  req.segment = q.number("segment", 1e-4, 3600);
  return req;
}

RolloutRequest request_from_json(const Json& j, const std::string& path) {
  using namespace json_detail;
  if (!j.is_object()) throw InputError(path, "must be an object");
  RolloutRequest req;
  for (const auto& [key, value] : j.items()) {
    const std::string f = join(path, key);
    if (key == "start") req.start = vec3(value, f);
    else if (key == "goal") req.goal = vec3(value, f);
    else if (key == "start_orientation") req.start_orientation = quat_wxyz(value, f);
    else if (key == "goal_orientation") req.goal_orientation = quat_wxyz(value, f);
    else if (key == "start_velocity") req.start_velocity = vec3(value, f);
    else if (key == "duration" || key == "tau") {
      if (req.duration) throw InputError(f, "give duration or tau (the same), not both");
      req.duration = number(value, f);
    }
    else if (key == "dt") req.dt = number(value, f);
    else if (key == "goal_tolerance") req.goal_tolerance = number(value, f);
    else if (key == "continue_past_tau") req.continue_past_tau = boolean(value, f);
    else if (key == "max_overtime") req.max_overtime = number(value, f);
    else if (key == "start_time") req.start_time = number(value, f);
    else if (key == "segment") req.segment = number(value, f);
    else throw InputError(f, "is not a trajectory request field");
  }
  if (!req.start) throw InputError(join(path, "start"), "is required");
  if (!req.goal) throw InputError(join(path, "goal"), "is required");
  for (const auto* p : {&*req.start, &*req.goal})
    if (p->cwiseAbs().maxCoeff() > kWorkspace) throw InputError(path, "start and goal coordinates must be within " + std::to_string(static_cast<int>(kWorkspace)) + " m");
  return req;
}

// The plans of the requests served lately (what a robot cell asks again costs one rollout); set
// MIMIC_PLAN_MEMO=0 to plan every request afresh (bench/trajectory_load.sh measures both).
PlanMemo& plan_memo() {
  static PlanMemo memo([] {
    const char* v = std::getenv("MIMIC_PLAN_MEMO");
    return v && std::string(v) == "0" ? std::size_t{0} : std::size_t{8192};
  }());
  return memo;
}

// The rollout within the robot's limits; a refusal as the 422 that names the limit and its peak
// (limit_exceeded) or the first time the path is out of reach (unreachable).
plan::PlannedTrajectory run(const App& app, const SkillModel& model, RolloutRequest req, const plan::PlanOptions& options,
                            const std::string& digest) {
  req.max_samples = app.config().max_trajectory_samples;
  check_size(app, req, model);
  const std::string key = digest + "|" + plan::plan_key(req, options);
  // A strict request whose path keeps no margin: a 422 naming the obstacle (docs/obstacles.md).
  const auto checked = [&](plan::PlannedTrajectory planned) {
    if (planned.avoidance)
      if (const auto refusal = plan::obstacle_refusal(*planned.avoidance, options.obstacles))
        throw ApiError(http::status::unprocessable_entity, "obstacle_not_cleared", refusal->message, refusal->field);
    return planned;
  };
  try {
    if (options.limits)
      if (const auto known = plan_memo().find(key)) return checked(plan::replan(model, req, options, *known));
    plan::PlannedTrajectory planned = plan::plan_trajectory(model, req, served_robot(), options);
    if (options.limits) plan_memo().keep(key, plan::outcome_of(planned));
    return checked(std::move(planned));
  } catch (const robot::LimitError& e) {
    if (options.limits) {
      plan::PlanOutcome refused;
      refused.refused_field = e.field();
      refused.refused_message = e.reason();
      refused.unreachable = e.kind() == robot::LimitError::Kind::unreachable;
      plan_memo().keep(key, refused);
    }
    throw ApiError(http::status::unprocessable_entity,
                   e.kind() == robot::LimitError::Kind::unreachable ? "unreachable" : "limit_exceeded", e.what(), e.field());
  }
}

// obstacles (a JSON array, schema/obstacles.schema.json), obstacles_policy and held_size, from
// a query's text or a batch body's members alike; throws InputError naming the field.
plan::ObstacleOptions obstacle_options(const std::optional<Json>& obstacles, const std::optional<std::string>& policy,
                                       const std::optional<std::string>& held_size) {
  plan::ObstacleOptions o;
  if (obstacles) o.obstacles = obstacles_from_json(*obstacles, "obstacles");
  o.best_effort = plan::obstacles_policy_best_effort(policy);
  if (held_size) o.held_size = plan::held_size_of(*held_size, "held_size");
  return o;
}

plan::PlanOptions plan_options_of(const QueryReader& q) {
  try {
    plan::PlanOptions o = plan::plan_options(q.text("limits"), q.text("time_scaling"), served_robot());
    std::optional<Json> obstacles;
    if (const auto text = q.text("obstacles")) {
      obstacles = Json::parse(*text, nullptr, false);
      if (obstacles->is_discarded()) throw InputError("obstacles", "must be a JSON array of obstacles (URL-encoded)");
    }
    o.obstacles = obstacle_options(obstacles, q.text("obstacles_policy"), q.text("held_size"));
    return o;
  } catch (const InputError& e) {
    throw ApiError(http::status::bad_request, "invalid_parameter", e.reason(), e.field());
  }
}

// precision=full (every double exactly) or a number of decimals, 0 to 15 (default 9: nm, nrad).
NumberFormat precision_of(const QueryReader& q) {
  const auto p = q.text("precision");
  if (!p) return NumberFormat::fixed(9);
  if (*p == "full") return NumberFormat::full();
  return NumberFormat::fixed(static_cast<int>(*q.integer("precision", 0, 15)));
}

std::string format_of(const Request& r, bool joint_space) {
  if (joint_space) {  // joint positions: JSON (and its msgpack) or CSV; no figure
    const auto f = QueryReader(r).text("format");
    if (f && *f != "json" && *f != "csv" && *f != "msgpack")
      throw ApiError(http::status::bad_request, "invalid_parameter", "with space=joint, format must be json, csv or msgpack", "format");
  }
  if (auto f = QueryReader(r).text("format")) {
    if (*f != "json" && *f != "csv" && *f != "msgpack" && *f != "svg")
      throw ApiError(http::status::bad_request, "invalid_parameter", "format must be json, csv, msgpack or svg", "format");
    return *f;
  }
  return negotiate_or_406(r, {{"json", "application/json"},
                              {"csv", "text/csv"},
                              {"msgpack", "application/msgpack"},
                              {"msgpack", "application/x-msgpack"},
                              {"svg", "image/svg+xml"}});
}

// The paper's Fig. 5 for a generated trajectory: X, Y, Z, yaw, pitch, roll and gripper beside the
// demonstration the version learned from (as it learned it: a hand track mean-filtered with the
// version's window, with its thumb-index distance), on the trajectory's time axis by phase.
// Without a demo (an imported version) the trajectory alone.
std::string trajectory_figure(App& app, const Request& r, const Resolved& skill, double duration, const Trajectory& traj) {
  const storage::VersionRow row = app.store().version(r.param("lib"), r.param("skill"), skill.version);
  std::optional<DemoOverlay> demo;
  if (row.demo_id) {
    const storage::DemoRow d = app.store().demo(*row.demo_id);
    if (d.content && d.content_kind) {
      const Json content = Json::parse(*d.content);
      if (*d.content_kind == "hand_track") {
        demo = demo_overlay(track_as_learned(hand_track_from_json(content), skill.model->skill().params));
      } else {
        demo = demo_overlay(demonstration_from_json(content));
      }
      fit_to_duration(*demo, duration, "demo");
    }
  }
  const std::string title = r.param("lib") + "/" + r.param("skill") + " version " + std::to_string(skill.version);
  return pose_plot_svg(title, {pose_series(traj, "generated", "#1f5fbf", false)}, "gripper [1 closed]",
                       demo ? &*demo : nullptr);
}

bool joint_space_of(const QueryReader& q) {
  const auto space = q.text("space");
  if (space && *space != "cartesian" && *space != "joint")
    throw ApiError(http::status::bad_request, "invalid_parameter", "space must be cartesian (the default) or joint", "space");
  return space && *space == "joint";
}

}  // namespace

const robot::Robot& served_robot() { return robot::Robot::panda(); }

PreparedTrajectory prepare_trajectory(App& app, const Request& r) {
  QueryReader q(r);
  const RolloutRequest req = request_from_query(r);
  const plan::PlanOptions plan = plan_options_of(q);
  const bool joint_space = joint_space_of(q);
  const Resolved skill = resolve(app, r.param("lib"), r.param("skill"), q.integer("version", 1, INT64_MAX), q.text("alias"));
  for (const auto& [key, value] : r.query) {
    static const std::set<std::string> known = {"start", "goal", "start_velocity", "start_orientation", "goal_orientation", "duration", "tau", "dt",
                                                "goal_tolerance", "continue_past_tau", "max_overtime", "start_time", "segment",
                                                "format", "version", "alias", "precision", "limits", "time_scaling", "space",
                                                "spread", "via", "obstacles", "obstacles_policy", "held_size"};
    if (!known.count(key))
      throw ApiError(http::status::bad_request, "invalid_parameter", "unknown query parameter '" + key + "'", key);
  }
  return {req, plan, joint_space, skill.version, skill.digest, skill.model};
}

plan::PlannedTrajectory roll_out(const App& app, const PreparedTrajectory& p) { return run(app, *p.model, p.request, p.plan, p.digest); }

void add_trajectory_routes(Router& router, App& app) {
  // The robot whose limits every trajectory is held to (docs/robot.md).
  router.add(http::verb::get, "/v1/robot", [](Request&) { return json_response(http::status::ok, plan::robot_json(served_robot())); });
  router.add(http::verb::get, "/v1/libraries/{lib}/skills/{skill}/trajectory", [&app](Request& r) {
    QueryReader q(r);
    const std::string format = format_of(r, joint_space_of(q));
    PreparedTrajectory prepared = prepare_trajectory(app, r);
    const Resolved skill{prepared.version, prepared.digest, prepared.model};
    // A version learned from several demos: its spread, its via-points (server/routes/served_distribution.hpp).
    const DistributionRequest asked = distribution_request(q);
    if (asked.spread && prepared.joint_space)
      throw ApiError(http::status::bad_request, "invalid_parameter", "spread is of the Cartesian path: not with space=joint", "spread");
    const ServedDistribution distribution =
        apply_distribution(app, r.param("lib"), r.param("skill"), prepared, asked, q.text("via").value_or(""));
    const NumberFormat precision = precision_of(q);
    // The same build, digest, format and query give the same bytes: a matching If-None-Match
    // needs no rollout.
    const std::string etag = entity_tag({build_info().version, skill.digest, format, canonical_query(r)});
    const bool by_accept = !q.has("format");
    if (auto unchanged = not_modified(r, etag, by_accept)) return *unchanged;
    const plan::PlannedTrajectory planned = roll_out(app, prepared);
    const Trajectory& traj = planned.limited.trajectory;
    Response res;
    set_cache_headers(res, etag, by_accept);
    std::string members;
    plan::append_limits_members(members, served_robot(), planned);
    std::vector<SampleSpread> spread;
    if (asked.spread) {
      spread = spread_of(distribution, prepared, planned);
      append_spread_members(members, spread, precision);
    }
    if (planned.avoidance) {
      plan::append_obstacles_members(members, *planned.avoidance, prepared.plan.obstacles);
      res.headers["X-Mimic-Obstacles-Clear"] = planned.avoidance->clear ? "true" : "false";  // CSV's one place for it
    }
    if (prepared.joint_space) {
      plan::JointTrajectory joints;
      try {
        joints = plan::joint_trajectory(served_robot(), planned);
      } catch (const robot::LimitError& e) {
        throw ApiError(http::status::unprocessable_entity, "unreachable", e.what(), e.field());
      }
      if (format == "csv") {
        res.content_type = "text/csv";
        plan::write_joint_trajectory_csv(joints, res.body, precision);
      } else {
        plan::write_joint_trajectory_json(joints, members, res.body, precision);
        if (format == "msgpack") {
          res.content_type = "application/msgpack";
          const auto bytes = Json::to_msgpack(Json::parse(res.body));
          res.body.assign(bytes.begin(), bytes.end());
        }
      }
    } else if (format == "csv") {
      res.content_type = "text/csv";
      write_trajectory_csv(traj, res.body, precision);
      if (asked.spread) res.body = with_spread_columns(res.body, spread, precision);
    } else if (format == "msgpack") {
      res.content_type = "application/msgpack";
      Json doc = to_json(traj);
      doc.update(Json::parse("{" + members.substr(1) + "}"));
      const auto bytes = Json::to_msgpack(doc);
      res.body.assign(bytes.begin(), bytes.end());
    } else if (format == "svg") {
      res.content_type = "image/svg+xml";
      res.body = trajectory_figure(app, r, skill, planned.requested_duration * planned.limited.scale.factor, traj);
    } else {
      write_trajectory_json(traj, res.body, precision, members);
    }
    if (planned.limits_applied) {  // CSV has no other place for them
      std::string factor;
      append_number(factor, planned.limited.scale.factor, NumberFormat::fixed(6));
      res.headers["X-Mimic-Time-Scale"] = factor;
      if (planned.limited.scale.binding) res.headers["X-Mimic-Binding-Limit"] = robot::limit_name(*planned.limited.scale.binding);
      res.headers["X-Mimic-Within-Limits"] = planned.limited.feasibility.within_limits() ? "true" : "false";
    }
    res.headers["X-Mimic-Skill-Version"] = std::to_string(skill.version);
    res.headers["X-Mimic-Skill-Digest"] = skill.digest;
    std::string distance;
    append_number(distance, traj.goal_distance, NumberFormat::fixed(9));
    res.headers["X-Mimic-Goal-Distance"] = distance;  // CSV has no other place for it
    return res;
  });
  router.add(http::verb::post, "/v1/libraries/{lib}/skills/{skill}/trajectories", [&app](Request& r) {
    const Json body = json_body(r);
    if (!body.is_object() || !body.contains("requests") || !body["requests"].is_array())
      throw ApiError(http::status::bad_request, "invalid_field", "requests (an array of {start, goal, ...}) is required", "requests");
    const Json& list = body["requests"];
    if (list.empty() || list.size() > app.config().max_batch)
      throw ApiError(http::status::bad_request, "invalid_field",
                     "requests must hold 1 to " + std::to_string(app.config().max_batch) + " start/goal pairs", "requests");
    std::optional<std::int64_t> version;
    std::optional<std::string> alias;
    if (body.contains("version")) {
      if (!body["version"].is_number_integer() || body["version"].get<std::int64_t>() < 1)
        throw ApiError(http::status::bad_request, "invalid_field", "version must be a positive integer", "version");
      version = body["version"].get<std::int64_t>();
    }
    if (body.contains("alias")) {
      if (!body["alias"].is_string()) throw ApiError(http::status::bad_request, "invalid_field", "alias must be a string", "alias");
      alias = body["alias"].get<std::string>();
    }
    NumberFormat precision = NumberFormat::fixed(9);
    if (body.contains("precision")) {
      const Json& p = body["precision"];
      if (p.is_string() && p.get<std::string>() == "full")
        precision = NumberFormat::full();
      else if (p.is_number_integer() && p.get<int>() >= 0 && p.get<int>() <= 15)
        precision = NumberFormat::fixed(p.get<int>());
      else
        throw ApiError(http::status::bad_request, "invalid_field", "precision must be \"full\" or 0 to 15 decimals", "precision");
    }
    plan::PlanOptions options;
    try {
      const auto text_field = [&](const char* name) -> std::optional<std::string> {
        if (!body.contains(name)) return std::nullopt;
        if (!body[name].is_string()) throw InputError(name, "must be a string");
        return body[name].get<std::string>();
      };
      options = plan::plan_options(text_field("limits"), text_field("time_scaling"), served_robot());
      options.obstacles = obstacle_options(body.contains("obstacles") ? std::optional<Json>(body["obstacles"]) : std::nullopt,
                                           text_field("obstacles_policy"), text_field("held_size"));
    } catch (const InputError& e) {
      throw ApiError(http::status::bad_request, "invalid_field", e.reason(), e.field());
    }
    const Resolved skill = resolve(app, r.param("lib"), r.param("skill"), version, alias);
    std::vector<RolloutRequest> requests;
    for (std::size_t i = 0; i < list.size(); ++i) requests.push_back(request_from_json(list[i], "requests[" + std::to_string(i) + "]"));
    // The whole batch within its budget before any rollout (docs/api.md#limits): each pair's limit
    // alone let 100 pairs ask for 10 million samples, a 2.4 GB reply.
    double samples = 0;
    for (const RolloutRequest& req : requests)
      if (const double n = samples_asked(req, *skill.model); n > 0 && n < 1e15) samples += n;  // else its own check names it
    if (samples > static_cast<double>(app.config().max_batch_samples))
      throw ApiError(http::status::unprocessable_entity, "too_many_samples",
                     "the batch asks for up to " + std::to_string(static_cast<std::uint64_t>(samples)) + " samples in all, more than the " +
                         std::to_string(app.config().max_batch_samples) + " one batch may have: send fewer pairs, or raise dt",
                     "requests");
    std::string out = "{\"version\":" + std::to_string(skill.version) + ",\"digest\":\"" + skill.digest + "\",\"trajectories\":[";
    std::string one, members;
    for (std::size_t i = 0; i < requests.size(); ++i) {
      plan::PlannedTrajectory planned;
      const std::string at = "requests[" + std::to_string(i) + "]";
      try {
        planned = run(app, *skill.model, requests[i], options, skill.digest);
      } catch (const InputError& e) {
        throw InputError(at + "." + e.field(), e.reason());
      } catch (const ApiError& e) {
        throw ApiError(e.status(), e.code(), at + ": " + e.what(), e.field().empty() ? at : at + "." + e.field());
      }
      members.clear();
      plan::append_limits_members(members, served_robot(), planned);
      if (planned.avoidance) plan::append_obstacles_members(members, *planned.avoidance, options.obstacles);
      write_trajectory_json(planned.limited.trajectory, one, precision, members);
      one.pop_back();  // the newline
      if (i == 0 && planned.limited.trajectory.size() > 0)  // the reply's size from its first trajectory's: one allocation, not doublings
        out.reserve(static_cast<std::size_t>(static_cast<double>(one.size()) / static_cast<double>(planned.limited.trajectory.size()) * samples * 1.02) + 4096);
      if (i) out += ',';
      out += one;
    }
    out += "]}\n";
    return Response{http::status::ok, "application/json", std::move(out), {}};
  });
}

}  // namespace mimic::server
