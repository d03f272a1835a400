#include "server/routes/aligned_demos.hpp"

#include <deque>
#include <map>
#include <mutex>

#include "core/json/json_codec.hpp"
#include "core/json/json_text.hpp"
#include "learn/features/prepared_demonstration.hpp"
#include "learn/promp/time_alignment.hpp"
#include "server/http/caching.hpp"
#include "server/http/query.hpp"
#include "server/routes/routes.hpp"

namespace mimic::server {
namespace {

// A stored demo's content prepared as POST .../versions with demos prepares it (versions_from_demos.cpp).
Demonstration prepared(const storage::DemoRow& d, const LearnParams& params) {
  const Json content = parse_json_text(*d.content, "content");
  return prepare_content(*d.content_kind, content, params).demo;
}

// The bodies served lately, by version (its content and its demos never change; a number reused
// after a library is deleted and learned again has another digest or creation time): the explorer
// asks again on every view, and aligning many long demos takes longer than reading them.
class AlignedMemo {
 public:
  std::optional<std::string> find(const std::string& key) {
    std::lock_guard lock(mutex_);
    const auto it = bodies_.find(key);
    return it == bodies_.end() ? std::nullopt : std::optional(it->second);
  }
  void keep(const std::string& key, const std::string& body) {
    if (body.size() > kMaxBytes / 4) return;  // a few large ones would crowd out the rest
    std::lock_guard lock(mutex_);
    if (!bodies_.emplace(key, body).second) return;
    order_.push_back(key);
    bytes_ += body.size();
    while (bytes_ > kMaxBytes) {  // the oldest go first
      bytes_ -= bodies_.at(order_.front()).size();
      bodies_.erase(order_.front());
      order_.pop_front();
    }
  }

 private:
  static constexpr std::size_t kMaxBytes = 16u << 20;  // 16 MiB: a few dozen versions of five demos
  std::size_t bytes_ = 0;
  std::mutex mutex_;
  std::map<std::string, std::string> bodies_;
  std::deque<std::string> order_;
};

AlignedMemo& memo() {
  static AlignedMemo m;
  return m;
}

}  // namespace

Response aligned_demos(App& app, const std::string& lib, const std::string& skill, std::int64_t n) {
  storage::SkillStore& store = app.store();
  const storage::VersionRow v = store.version(lib, skill, n);
  const std::string key = lib + '\n' + skill + '\n' + std::to_string(n) + '\n' + v.digest + '\n' + v.created_at;
  if (auto body = memo().find(key)) {
    Response res = json_response(http::status::ok, Json::object());
    res.body = std::move(*body);
    return res;
  }
  const Json lineage = parse_json_text(v.lineage, "lineage");
  const Json quality = parse_json_text(v.quality, "quality");
  if (!lineage.contains("demos") || !quality.contains("distribution"))
    throw ApiError(http::status::unprocessable_entity, "no_distribution",
                   "version " + std::to_string(n) + " was learned from one demo: it has no aligned demos (docs/promp.md)", "version");
  const LearnParams params = learn_params_from_json(parse_json_text(v.params, "params"));
  std::vector<Demonstration> demos;
  Json rows = Json::array();
  const Json& per_demo = quality["distribution"]["per_demo"];
  for (std::size_t i = 0; i < lineage["demos"].size(); ++i) {
    const std::int64_t id = lineage["demos"][i].at("demo_id").get<std::int64_t>();
    const storage::DemoRow d = store.demo(id);  // kept while a version names it (docs/promp.md#stored-and-served)
    if (d.status != storage::Status::done || !d.content || !d.content_kind)
      throw ApiError(http::status::conflict, "demo_not_ready", "demo " + std::to_string(id) + " has no extracted content", "version");
    demos.push_back(prepared(d, params));
    const Json report = i < per_demo.size() ? per_demo[i] : Json::object();
    rows.push_back({{"index", i}, {"demo_id", id}, {"used", report.value("used", true)}, {"outlier", report.value("outlier", false)}});
  }
  const AlignedDemos aligned = align_demonstrations(demos);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Demonstration& a = aligned.demos[i];
    Json position = Json::array();
    for (const Vec3& p : a.position) position.push_back({p.x(), p.y(), p.z()});
    rows[i]["position"] = std::move(position);
    rows[i]["grip"] = a.grip;
    rows[i]["alignment_cost"] = aligned.cost[i];
  }
  Response res = json_response(http::status::ok, {{"version", n}, {"reference", aligned.reference}, {"t", aligned.t}, {"demos", rows}});
  memo().keep(key, res.body);
  return res;
}

void add_aligned_demo_routes(Router& router, App& app) {
  router.add(http::verb::get, "/v1/libraries/{lib}/skills/{skill}/versions/{n}/aligned_demos", [&app](Request& r) {
    require_name(r.param("lib"), "library");
    require_name(r.param("skill"), "skill");
    Response res = aligned_demos(app, r.param("lib"), r.param("skill"), path_id(r, "n", "version"));
    // Tagged by its body, as a version is (a library deleted and learned again reuses numbers).
    const std::string etag = entity_tag({res.body});
    if (auto unchanged = not_modified(r, etag, false)) return *unchanged;
    set_cache_headers(res, etag, false);
    return res;
  });
}

}  // namespace mimic::server
