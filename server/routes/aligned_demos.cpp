#include "server/routes/aligned_demos.hpp"

#include "core/error.hpp"
#include "core/json/json_text.hpp"
#include "learn/promp/aligned_set_json.hpp"
#include "server/http/caching.hpp"
#include "server/http/query.hpp"
#include "server/routes/routes.hpp"

namespace mimic::server {
namespace {

// The local demo ids of the version's inputs, in order, or nulls: a version imported (or migrated)
// from another store has no local demos (its `demo` is null), and its lineage's ids name the
// origin's demos, not this store's (docs/promp.md#stored-and-served).
std::vector<Json> local_demo_ids(const storage::VersionRow& v, std::size_t count) {
  std::vector<Json> ids(count, nullptr);
  if (!v.demo_id) return ids;
  const Json lineage = Json::parse(v.lineage, nullptr, false);
  if (!lineage.is_object() || !lineage.contains("demos") || !lineage["demos"].is_array() || lineage["demos"].size() != count)
    return ids;
  for (std::size_t i = 0; i < count; ++i) {
    const Json& d = lineage["demos"][i];
    if (d.is_object() && d.contains("demo_id") && d["demo_id"].is_number_integer()) ids[i] = d["demo_id"];
  }
  return ids;
}

}  // namespace

Response aligned_demos(App& app, const std::string& lib, const std::string& skill, std::int64_t n) {
  storage::SkillStore& store = app.store();
  const storage::VersionRow v = store.version(lib, skill, n);
  const auto document = store.version_distribution(lib, skill, n);
  const Json distribution = document ? parse_json_text(*document, "distribution") : Json();
  if (!distribution.is_object() || !distribution.contains("aligned"))
    throw ApiError(http::status::unprocessable_entity, "no_distribution",
                   "version " + std::to_string(n) +
                       (document ? " keeps no aligned demos (imported from an export made before they were kept)"
                                 : " was learned from one demo: it has no aligned demos") + " (docs/promp.md)",
                   "version");
  AlignedSet set;
  try {
    set = aligned_set_from_json(distribution["aligned"]);
  } catch (const InputError& e) {  // validated when stored; a store edited by hand
    throw ApiError(http::status::unprocessable_entity, "no_distribution",
                   "version " + std::to_string(n) + "'s stored aligned demos are not valid: " + e.reason(), "version");
  }
  const std::vector<Json> ids = local_demo_ids(v, set.position.size());
  Json rows = Json::array();
  for (std::size_t i = 0; i < set.position.size(); ++i) {
    Json position = Json::array();
    for (const Vec3& p : set.position[i]) position.push_back({p.x(), p.y(), p.z()});
    rows.push_back({{"index", i},
                    {"demo_id", ids[i]},
                    {"used", bool(set.used[i])},
                    {"outlier", bool(set.outlier[i])},
                    {"position", std::move(position)},
                    {"grip", set.grip[i]},
                    {"alignment_cost", set.cost[i]}});
  }
  return json_response(http::status::ok, {{"version", n}, {"reference", set.reference}, {"t", set.t}, {"demos", rows}});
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
