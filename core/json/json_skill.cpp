#include "core/json/json_codec.hpp"
#include "core/json/json_reader.hpp"

namespace mimic {
using namespace json_detail;
namespace {

Json weights_json(const Eigen::Matrix<double, 3, Eigen::Dynamic>& w) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) {
    Json row = Json::array();
    for (Eigen::Index c = 0; c < w.cols(); ++c) row.push_back(w(r, c));
    rows.push_back(row);
  }
  return rows;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> weights_from(const Json& j, const std::string& path,
                                                      int bases) {
  const Json& rows = array(j, path, 3);
  Eigen::Matrix<double, 3, Eigen::Dynamic> w(3, bases);
  for (int r = 0; r < 3; ++r) {
    const std::string rp = index(path, static_cast<std::size_t>(r));
    const Json& row = array(rows[static_cast<std::size_t>(r)], rp, static_cast<std::size_t>(bases));
    for (int c = 0; c < bases; ++c)
      w(r, c) = number(row[static_cast<std::size_t>(c)], index(rp, static_cast<std::size_t>(c)));
  }
  return w;
}

}  // namespace

Json to_json(const Skill& s) {
  Json profile = Json::array();
  for (std::size_t i = 0; i < s.profile.size(); ++i)
    profile.push_back({{"u", s.profile_u[i]}, {"q", quat_json(s.profile[i])}});
  Json orientation = {{"start", quat_json(s.start_orientation)},
                      {"goal", quat_json(s.goal_orientation)},
                      {"weights", weights_json(s.orientation_weights)},
                      {"profile", profile}};
  if (s.params.orientation == OrientationMode::euler) {
    orientation["euler_weights"] = weights_json(s.euler_weights);
    orientation["euler_start"] = vec3_json(s.euler_start);
    orientation["euler_goal"] = vec3_json(s.euler_goal);
  }
  Json events = Json::array();
  for (const GripEvent& e : s.grip_events) events.push_back({{"u", e.u}, {"value", e.value}});
  return {
      {"kind", "skill"},
      {"schema_version", kSkillSchemaVersion},
      {"params", to_json(s.params)},
      {"tau", s.tau},
      {"demo_samples", s.demo_samples},
      {"position", {{"start", vec3_json(s.start)}, {"goal", vec3_json(s.goal)}, {"extent", s.extent},
                    {"weights", weights_json(s.position_weights)}}},
      {"orientation", orientation},
      {"gripper", {{"initial", s.grip_initial}, {"events", events}}},
      {"quality", to_json(s.quality)},
  };
}

Json to_json(const SkillQuality& q) {
  Json j = {{"reproduction_rmse", q.reproduction_rmse},
            {"reproduction_max", q.reproduction_max},
            {"orientation_rmse_deg", q.orientation_rmse_deg}};
  if (q.filtered_rmse) j["filtered_reproduction_rmse"] = *q.filtered_rmse;
  if (q.filtered_max) j["filtered_reproduction_max"] = *q.filtered_max;
  return j;
}

Skill skill_from_json(const Json& j) {
  check_header(j, "skill", kSkillSchemaVersion);
  Skill s;
  // A skill learned before orientation_follows existed turned its orientation with nothing, and
  // one learned before grip_approach its path with nothing near the grips: it keeps serving what
  // it was learned to (docs/dmp.md#scaled-exactly, #grip-approach).
  LearnParams before;
  before.orientation_follows = OrientationFollows::demo;
  before.grip_approach = GripApproach::path;
  s.params = learn_params_from_json(member(j, "params", ""), before, "params");
  s.params.damping = s.params.damping_or_default();
  s.tau = number(member(j, "tau", ""), "tau");
  if (s.tau <= 0) throw InputError("tau", "must be positive");
  s.demo_samples = static_cast<std::size_t>(integer(member(j, "demo_samples", ""), "demo_samples"));

  const Json& pos = member(j, "position", "");
  s.start = vec3(member(pos, "start", "position"), "position.start");
  s.goal = vec3(member(pos, "goal", "position"), "position.goal");
  // Skills learned before the scaled form had no extent; only the scaled form reads it.
  if (const auto e = pos.find("extent"); e != pos.end()) s.extent = number(*e, "position.extent");
  else if (s.params.formulation == Formulation::scaled) throw InputError("position.extent", "is required with formulation scaled");
  if (!(s.extent >= 0)) throw InputError("position.extent", "must not be negative");
  s.position_weights = weights_from(member(pos, "weights", "position"), "position.weights",
                                    s.params.bases);

  const Json& ori = member(j, "orientation", "");
  s.start_orientation = quat_wxyz(member(ori, "start", "orientation"), "orientation.start");
  s.goal_orientation = quat_wxyz(member(ori, "goal", "orientation"), "orientation.goal");
  s.orientation_weights = weights_from(member(ori, "weights", "orientation"),
                                       "orientation.weights", s.params.bases);
  if (s.params.orientation == OrientationMode::euler) {
    s.euler_weights = weights_from(member(ori, "euler_weights", "orientation"), "orientation.euler_weights",
                                   s.params.bases);
    s.euler_start = vec3(member(ori, "euler_start", "orientation"), "orientation.euler_start");
    s.euler_goal = vec3(member(ori, "euler_goal", "orientation"), "orientation.euler_goal");
  }
  const Json& prof = array(member(ori, "profile", "orientation"), "orientation.profile");
  if (prof.size() < 2) throw InputError("orientation.profile", "needs at least 2 samples");
  double last_u = -1;
  for (std::size_t i = 0; i < prof.size(); ++i) {
    const std::string p = index("orientation.profile", i);
    const double u = number(member(prof[i], "u", p), join(p, "u"));
    if (u <= last_u) throw InputError(join(p, "u"), "must increase");
    last_u = u;
    s.profile_u.push_back(u);
    s.profile.push_back(quat_wxyz(member(prof[i], "q", p), join(p, "q")));
  }

  const Json& grip = member(j, "gripper", "");
  s.grip_initial = number(member(grip, "initial", "gripper"), "gripper.initial");
  const Json& events = array(member(grip, "events", "gripper"), "gripper.events");
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string p = index("gripper.events", i);
    s.grip_events.push_back({number(member(events[i], "u", p), join(p, "u")),
                             number(member(events[i], "value", p), join(p, "value"))});
  }

  if (auto q = j.find("quality"); q != j.end()) {
    s.quality.reproduction_rmse = number(member(*q, "reproduction_rmse", "quality"),
                                         "quality.reproduction_rmse");
    s.quality.reproduction_max = number(member(*q, "reproduction_max", "quality"),
                                        "quality.reproduction_max");
    s.quality.orientation_rmse_deg = number(member(*q, "orientation_rmse_deg", "quality"),
                                            "quality.orientation_rmse_deg");
    if (const auto f = q->find("filtered_reproduction_rmse"); f != q->end())
      s.quality.filtered_rmse = number(*f, "quality.filtered_reproduction_rmse");
    if (const auto f = q->find("filtered_reproduction_max"); f != q->end())
      s.quality.filtered_max = number(*f, "quality.filtered_reproduction_max");
  }
  return s;
}

}  // namespace mimic
