#include "server/routes/versions_from_demos.hpp"

#include <set>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/json/json_text.hpp"
#include "server/data/data_dir.hpp"
#include "learn/features/prepared_demonstration.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/promp_json.hpp"
#include "server/routes/views.hpp"

namespace mimic::server {
namespace {

constexpr std::size_t kMaxDemos = 100;

std::vector<std::int64_t> demo_ids(const Json& body) {
  const Json& list = body["demos"];
  if (!list.is_array() || list.size() < 2 || list.size() > kMaxDemos)
    throw ApiError(http::status::bad_request, "invalid_field",
                   "demos must be an array of 2 to " + std::to_string(kMaxDemos) + " demo ids", "demos");
  std::vector<std::int64_t> ids;
  std::set<std::int64_t> seen;
  for (const Json& v : list) {
    ids.push_back(positive_id(v, "demos"));
    if (!seen.insert(ids.back()).second)
      throw ApiError(http::status::bad_request, "invalid_field", "demo " + std::to_string(ids.back()) + " is named twice", "demos");
  }
  return ids;
}

}  // namespace

Response learn_version_from_demos(App& app, const std::string& lib, const std::string& skill, const Json& body) {
  if (body.contains("demo"))
    throw ApiError(http::status::bad_request, "invalid_field", "give demo (one) or demos (several), not both", "demos");
  for (const auto& [key, value] : body.items())
    if (key != "demos" && key != "params" && key != "exclude_outliers")
      throw ApiError(http::status::bad_request, "invalid_field", key + " is not a field of a version learned from demos", key);
  const std::vector<std::int64_t> ids = demo_ids(body);
  const Json exclude = body.value("exclude_outliers", Json(false));
  if (!exclude.is_boolean())
    throw ApiError(http::status::bad_request, "invalid_field", "exclude_outliers must be true or false", "exclude_outliers");
  const LearnParams params = learn_params_from_json(body.value("params", Json::object()));
  storage::SkillStore& store = app.store();
  store.library(lib);
  std::vector<Demonstration> demos;
  LearnParams used = params;
  Json lineage_demos = Json::array();
  for (const std::int64_t id : ids) {
    const storage::DemoRow d = store.demo(id);
    if (d.status == storage::Status::failed)
      throw ApiError(http::status::conflict, "demo_failed", "demo " + std::to_string(id) + " failed extraction; upload it again", "demos");
    if (d.status != storage::Status::done || !d.content || !d.content_kind)
      throw ApiError(http::status::conflict, "demo_not_ready",
                     "demo " + std::to_string(id) + " is still being extracted: learn from it once its job is done", "demos");
    const Json content = parse_json_text(*d.content, "content");
    PreparedDemonstration p = *d.content_kind == "hand_track" ? prepare_track(hand_track_from_json(content), params)
                                                                : prepare_trajectory(demonstration_from_json(content), params);
    if (demos.empty()) used = p.used;
    demos.push_back(std::move(p.demo));
    lineage_demos.push_back({{"demo_id", id}, {"demo_name", d.name}, {"recording_sha256", d.recording_sha256}});
  }
  PrompOptions options;
  options.exclude_outliers = exclude.get<bool>();
  const Promp promp = learn_promp(demos, used, options);  // InputError: the app's 422 naming the field

  const Json ids_json = ids;
  storage::NewVersion v;
  v.demo_id = ids.front();
  v.params = to_json(promp.mean.params).dump();
  // The version's input is the demos (in order), the params and whether outliers were left out.
  v.params_digest = sha256_hex(to_json(params).dump() + "|demos=" + ids_json.dump() + "|exclude_outliers=" +
                               (options.exclude_outliers ? "true" : "false"));
  v.skill_json = to_json(promp.mean).dump();
  v.digest = sha256_hex(v.skill_json);
  Json quality = to_json(promp.mean.quality);
  quality["demo_samples"] = promp.mean.demo_samples;
  quality["tau"] = promp.mean.tau;
  quality["distribution"] = to_json(promp.quality);
  v.quality = quality.dump();
  const storage::DemoRow first = store.demo(ids.front());
  v.lineage = dump_json(Json{{"demo_id", first.id}, {"demo_name", first.name}, {"recording_sha256", first.recording_sha256},
                             {"demos", lineage_demos}});
  const bool existed = store.find_version(lib, skill, *v.demo_id, v.params_digest).has_value();
  const storage::VersionRow row = store.add_distribution_version(lib, skill, v, ids, distribution_json(promp).dump());
  const bool created = !existed;
  Response res = json_response(created ? http::status::created : http::status::ok, {{"version", version_view(row, false)}, {"job", nullptr}});
  res.headers["Location"] = "/v1/libraries/" + lib + "/skills/" + skill + "/versions/" + std::to_string(row.number);
  return res;
}

}  // namespace mimic::server
