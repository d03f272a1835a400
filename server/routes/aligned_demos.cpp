#include "server/routes/aligned_demos.hpp"

#include "core/error.hpp"
#include "core/json/json_text.hpp"
#include "learn/promp/aligned_set_json.hpp"
#include "server/http/caching.hpp"
#include "server/http/query.hpp"
#include "server/routes/routes.hpp"

namespace mimic::server {

Response aligned_demos(App& app, const std::string& lib, const std::string& skill, std::int64_t n) {
  storage::SkillStore& store = app.store();
  // The local demos of its inputs, in order (a 404 for a missing version): none for a version imported
  // (or migrated) from another store, whose lineage names the origin's demos, not this store's.
  const std::vector<std::int64_t> local = store.version_demos(lib, skill, n);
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
  const bool linked = local.size() == set.position.size();
  Json rows = Json::array();
  for (std::size_t i = 0; i < set.position.size(); ++i) {
    Json position = Json::array();
    for (const Vec3& p : set.position[i]) position.push_back({p.x(), p.y(), p.z()});
    rows.push_back({{"index", i},
                    {"demo_id", linked ? Json(local[i]) : Json(nullptr)},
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
