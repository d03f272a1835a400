#include "server/routes/versions_from_demos.hpp"

#include <set>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "learn/promp/promp.hpp"
#include "server/jobs/learn_from_demos.hpp"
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
  DemoSet set;
  set.demos = demo_ids(body);
  const Json exclude = body.value("exclude_outliers", Json(false));
  if (!exclude.is_boolean())
    throw ApiError(http::status::bad_request, "invalid_field", "exclude_outliers must be true or false", "exclude_outliers");
  set.exclude_outliers = exclude.get<bool>();
  const LearnParams params = learn_params_from_json(body.value("params", Json::object()));
  check_promp_params(params);  // InputError: the app's 422 naming the field
  storage::SkillStore& store = app.store();
  store.library(lib);
  for (const std::int64_t id : set.demos) {
    storage::DemoRow d;
    try {
      d = store.demo(id);
    } catch (const storage::NotFound&) {
      throw ApiError(http::status::not_found, "not_found", "demo " + std::to_string(id) + " does not exist", "demos");
    }
    if (d.status == storage::Status::failed)
      throw ApiError(http::status::conflict, "demo_failed", "demo " + std::to_string(id) + " failed extraction; upload it again", "demos");
    if (d.status != storage::Status::done || !d.content || !d.content_kind)
      throw ApiError(http::status::conflict, "demo_not_ready",
                     "demo " + std::to_string(id) + " is still being extracted: learn from it once its job is done", "demos");
  }
  const std::string params_json = to_json(params).dump();
  if (auto existing = store.find_version(lib, skill, set.demos.front(), demo_set_params_digest(params_json, set)))
    return json_response(http::status::ok, {{"version", version_view(store, *existing, false)}, {"job", nullptr}});
  app.require_job_capacity();
  const storage::JobRow job = store.enqueue_learn(set.demos.front(), {lib, skill, params_json, set.json()});
  app.jobs().notify();
  Response res = json_response(http::status::accepted, {{"version", nullptr}, {"job", job_view(job)}});
  res.headers["Location"] = "/v1/jobs/" + std::to_string(job.id);
  return res;
}

}  // namespace mimic::server
