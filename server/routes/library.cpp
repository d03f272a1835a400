// Libraries, skills, versions (MLflow-registry semantics), aliases, tags, export and import.
#include "core/json/json_codec.hpp"
#include "core/json/json_reader.hpp"
#include "learn/promp/promp_json.hpp"
#include "server/data/data_dir.hpp"
#include "server/http/caching.hpp"
#include "server/http/query.hpp"
#include "server/routes/imported_report.hpp"
#include "server/routes/routes.hpp"
#include "server/routes/served_distribution.hpp"
#include "server/routes/versions_from_demos.hpp"
#include "server/routes/views.hpp"

namespace mimic::server {
namespace {

constexpr int kExportSchemaVersion = 1;

std::string lib_of(const Request& r) {
  require_name(r.param("lib"), "library");
  return r.param("lib");
}
std::string skill_of(const Request& r) {
  require_name(r.param("skill"), "skill");
  return r.param("skill");
}
std::int64_t version_of(const Request& r) { return path_id(r, "n", "version"); }

Json export_document(const storage::SkillStore::LibraryExport& e) {
  Json skills = Json::array();
  for (const auto& s : e.skills) {
    Json versions = Json::array();
    for (const auto& v : s.versions) {
      versions.push_back({{"number", v.number},
                          {"params", Json::parse(v.params)},
                          {"params_digest", v.params_digest},
                          {"skill", Json::parse(v.skill_json)},
                          {"digest", v.digest},
                          {"quality", Json::parse(v.quality)},
                          {"lineage", Json::parse(v.lineage)},
                          {"created_at", v.created_at},
                          {"description", v.description},
                          {"tags", Json::parse(v.tags)},
                          {"archived", v.archived}});
      // Learned from several demos: the distribution it serves spread and via-points from (docs/promp.md).
      if (const auto d = s.distributions.find(v.number); d != s.distributions.end())
        versions.back()["distribution"] = Json::parse(d->second);
    }
    skills.push_back({{"name", s.skill.name},
                      {"description", s.skill.description},
                      {"created_at", s.skill.created_at},
                      {"aliases", s.skill.aliases},
                      {"tags", s.skill.tags},
                      {"default_alias", s.skill.default_alias ? Json(*s.skill.default_alias) : Json(nullptr)},
                      {"versions", versions}});
  }
  return {{"kind", "library_export"},
          {"schema_version", kExportSchemaVersion},
          {"library", library_view(e.library)},
          {"skills", skills}};
}

// Reads and checks an export document: names, every skill document parses, every digest matches.
storage::SkillStore::LibraryExport import_document(const Json& j) {
  using namespace json_detail;
  check_header(j, "library_export", kExportSchemaVersion);
  storage::SkillStore::LibraryExport e;
  const Json& lib = member(j, "library", "");
  e.library.name = string(member(lib, "name", "library"), "library.name");
  require_name(e.library.name, "library.name");
  e.library.description = lib.contains("description") ? string(lib["description"], "library.description") : "";
  e.library.created_at = lib.contains("created_at") ? string(lib["created_at"], "library.created_at") : "";
  const Json& skills = array(member(j, "skills", ""), "skills");
  for (std::size_t i = 0; i < skills.size(); ++i) {
    const std::string p = index("skills", i);
    storage::SkillStore::SkillExport s;
    s.skill.name = string(member(skills[i], "name", p), join(p, "name"));
    require_name(s.skill.name, join(p, "name"));
    s.skill.description = skills[i].contains("description") ? string(skills[i]["description"], join(p, "description")) : "";
    s.skill.created_at = skills[i].contains("created_at") ? string(skills[i]["created_at"], join(p, "created_at")) : "";
    const Json& versions = array(member(skills[i], "versions", p), join(p, "versions"));
    for (std::size_t k = 0; k < versions.size(); ++k) {
      const std::string vp = index(join(p, "versions"), k);
      const Json& v = versions[k];
      storage::VersionRow row;
      row.number = integer(member(v, "number", vp), join(vp, "number"));
      const Json& skill_doc = member(v, "skill", vp);
      const Skill skill = skill_from_json(skill_doc);  // a skill this build can roll out
      row.skill_json = skill_doc.dump();
      row.digest = string(member(v, "digest", vp), join(vp, "digest"));
      if (sha256_hex(row.skill_json) != row.digest)
        throw InputError(join(vp, "digest"), "does not match the skill document");
      row.params = member(v, "params", vp).dump();
      row.params_digest = string(member(v, "params_digest", vp), join(vp, "params_digest"));
      row.quality = member(v, "quality", vp).dump();
      row.lineage = member(v, "lineage", vp).dump();
      row.created_at = v.contains("created_at") ? string(v["created_at"], join(vp, "created_at")) : "";
      row.description = v.contains("description") ? string(v["description"], join(vp, "description")) : "";
      if (v.contains("tags")) {
        if (!v["tags"].is_object()) throw InputError(join(vp, "tags"), "must be an object of strings");
        for (const auto& [tk, tv] : v["tags"].items()) string(tv, join(join(vp, "tags"), tk));
        row.tags = v["tags"].dump();
      }
      row.archived = v.contains("archived") && boolean(v["archived"], join(vp, "archived"));
      // A distribution this build serves from (an export made before distributions were carried has none).
      if (v.contains("distribution")) {
        try {
          promp_from_json(v["distribution"], skill);
        } catch (const InputError& bad) {
          throw InputError(join(vp, "distribution"), bad.reason());
        }
        s.distributions[row.number] = v["distribution"].dump();
      }
      check_imported_report(member(v, "quality", vp), member(v, "lineage", vp),
                            v.contains("distribution") ? &v["distribution"] : nullptr, vp);
      s.versions.push_back(std::move(row));
    }
    if (skills[i].contains("aliases"))
      for (const auto& [alias, n] : skills[i]["aliases"].items()) {
        require_name(alias, join(p, "aliases"));
        s.skill.aliases[alias] = integer(n, join(join(p, "aliases"), alias));
      }
    if (skills[i].contains("tags"))
      for (const auto& [k, v] : skills[i]["tags"].items()) s.skill.tags[k] = string(v, join(join(p, "tags"), k));
    if (skills[i].contains("default_alias") && !skills[i]["default_alias"].is_null()) {
      s.skill.default_alias = string(skills[i]["default_alias"], join(p, "default_alias"));
      if (!s.skill.aliases.count(*s.skill.default_alias))
        throw InputError(join(p, "default_alias"), "is not one of the skill's aliases");
    }
    e.skills.push_back(std::move(s));
  }
  return e;
}

// A PATCH's "tags": an object of strings (keys up to 64, values up to 1000 characters).
std::map<std::string, std::string> tags_field(const Json& v) {
  if (!v.is_object()) throw ApiError(http::status::bad_request, "invalid_field", "tags must be an object of strings", "tags");
  std::map<std::string, std::string> tags;
  for (const auto& [tk, tv] : v.items()) {
    if (!tv.is_string() || tk.empty() || tk.size() > 64 || tv.get<std::string>().size() > 1000)
      throw ApiError(http::status::bad_request, "invalid_field", "tag " + tk + " must be a string (keys up to 64, values up to 1000 characters)", "tags." + tk);
    tags[tk] = tv.get<std::string>();
  }
  return tags;
}

// limit= (1..1000, default 100) and after= (a name, or for versions a number) of a listing.
storage::Page page_of(const QueryReader& q, bool numbered) {
  storage::Page page;
  page.limit = q.integer("limit", 1, 1000).value_or(100);
  if (numbered) {
    page.after = std::to_string(q.integer("after", 0, INT64_MAX).value_or(0));
  } else if (auto after = q.text("after")) {
    page.after = *after;
  }
  return page;
}

// The key of the last row of a full page, for after=; null on the last page.
template <class Row, class Key>
Json next_after(const std::vector<Row>& rows, const storage::Page& page, Key key) {
  return static_cast<std::int64_t>(rows.size()) == page.limit ? key(rows.back()) : Json(nullptr);
}

}  // namespace

void add_library_routes(Router& router, App& app) {
  auto& store = app.store();
  router.add(http::verb::post, "/v1/libraries", [&store](Request& r) {
    const Json body = json_body(r);
    if (!body.is_object() || !body.contains("name"))
      throw ApiError(http::status::bad_request, "invalid_field", "name is required", "name");
    const std::string name = text_field(body, "name", "", 64);
    require_name(name, "name");
    const auto row = store.create_library(name, text_field(body, "description", "", 10000));
    Response res = json_response(http::status::created, library_view(row));
    res.headers["Location"] = "/v1/libraries/" + name;
    return res;
  });
  router.add(http::verb::get, "/v1/libraries", [&store](Request& r) {
    const QueryReader q(r);
    const auto page = page_of(q, false);
    const std::string prefix = q.text("prefix").value_or("");
    Json items = Json::array();
    const auto rows = store.libraries(page, prefix);
    for (const auto& l : rows) items.push_back(library_view(l));
    return json_response(http::status::ok, {{"libraries", items}, {"next_after", next_after(rows, page, [](const auto& l) { return Json(l.name); })}});
  });
  router.add(http::verb::get, "/v1/libraries/{lib}", [&store](Request& r) {
    const std::string lib = lib_of(r);
    Json j = library_view(store.library(lib));
    Json skills = Json::array();
    for (const auto& s : store.skills(lib, {}, std::nullopt)) skills.push_back(skill_view(s));
    j["skills"] = skills;
    return json_response(http::status::ok, j);
  });
  router.add(http::verb::delete_, "/v1/libraries/{lib}", [&store](Request& r) {
    store.delete_library(lib_of(r));
    forget_distributions(r.param("lib"), std::nullopt);  // a library imported again may reuse its versions' digests
    return Response{http::status::no_content, "application/json", "", {}};
  });
  router.add(http::verb::get, "/v1/libraries/{lib}/export", [&store](Request& r) {
    Response res = json_response(http::status::ok, export_document(store.export_library(lib_of(r))));
    res.headers["Content-Disposition"] = "attachment; filename=\"" + r.param("lib") + ".json\"";
    return res;
  });
  router.add(http::verb::post, "/v1/libraries/import", [&store](Request& r) {
    const auto doc = import_document(json_body(r));
    store.import_library(doc);
    Response res = json_response(http::status::created, library_view(store.library(doc.library.name)));
    res.headers["Location"] = "/v1/libraries/" + doc.library.name;
    return res;
  });
  router.add(http::verb::get, "/v1/libraries/{lib}/skills", [&store](Request& r) {
    const QueryReader q(r);
    const auto page = page_of(q, false);
    std::optional<std::pair<std::string, std::string>> tag;
    if (auto t = q.text("tag")) {
      const auto colon = t->find(':');
      if (colon == std::string::npos || colon == 0)
        throw ApiError(http::status::bad_request, "invalid_parameter", "tag must be KEY:VALUE", "tag");
      tag.emplace(t->substr(0, colon), t->substr(colon + 1));
    }
    Json items = Json::array();
    const auto rows = store.skills(lib_of(r), page, tag);
    for (const auto& s : rows) items.push_back(skill_view(s));
    return json_response(http::status::ok, {{"skills", items}, {"next_after", next_after(rows, page, [](const auto& s) { return Json(s.name); })}});
  });
  router.add(http::verb::get, "/v1/libraries/{lib}/skills/{skill}", [&store](Request& r) {
    return json_response(http::status::ok, skill_view(store.skill(lib_of(r), skill_of(r))));
  });
  router.add(http::verb::delete_, "/v1/libraries/{lib}/skills/{skill}", [&store](Request& r) {
    store.delete_skill(lib_of(r), skill_of(r));
    forget_distributions(r.param("lib"), r.param("skill"));
    return Response{http::status::no_content, "", "", {}};
  });
  router.add(http::verb::patch, "/v1/libraries/{lib}/skills/{skill}", [&store](Request& r) {
    const std::string lib = lib_of(r), skill = skill_of(r);
    const Json body = json_body(r);
    if (!body.is_object()) throw ApiError(http::status::bad_request, "invalid_json", "the body must be an object", "body");
    storage::SkillStore::SkillUpdate update;
    auto& [description, tags, default_alias] = update;
    for (const auto& [k, v] : body.items()) {
      if (k == "description") {
        description = text_field(body, "description", "", 10000);
      } else if (k == "default_alias") {
        // An alias of the skill that unpinned trajectory requests follow; null: the latest.
        if (v.is_null()) {
          default_alias.emplace(std::nullopt);
        } else {
          if (!v.is_string()) throw ApiError(http::status::bad_request, "invalid_field", "default_alias must be an alias name or null", "default_alias");
          require_name(v.get<std::string>(), "default_alias");
          if (!store.skill(lib, skill).aliases.count(v.get<std::string>()))
            throw ApiError(http::status::unprocessable_entity, "unknown_alias",
                           "skill '" + lib + "/" + skill + "' has no alias '" + v.get<std::string>() + "': set it first", "default_alias");
          default_alias.emplace(v.get<std::string>());
        }
      } else if (k == "tags") {
        tags = tags_field(v);
      } else {
        throw ApiError(http::status::bad_request, "invalid_field", k + " cannot be changed (description, tags, default_alias)", k);
      }
    }
    store.update_skill(lib, skill, update);
    return json_response(http::status::ok, skill_view(store.skill(lib, skill)));
  });
  router.add(http::verb::post, "/v1/libraries/{lib}/skills/{skill}/versions", [&app, &store](Request& r) {
    const std::string lib = lib_of(r), skill = skill_of(r);
    const Json body = json_body(r);
    if (body.is_object() && body.contains("demos")) return learn_version_from_demos(app, lib, skill, body);
    if (!body.is_object() || !body.contains("demo"))
      throw ApiError(http::status::bad_request, "invalid_field", "demo (an integer demo id) is required", "demo");
    const std::int64_t demo_id = positive_id(body["demo"], "demo");
    const LearnParams params = learn_params_from_json(body.value("params", Json::object()));
    store.library(lib);
    const storage::DemoRow demo = store.demo(demo_id);
    if (demo.status == storage::Status::failed)
      throw ApiError(http::status::conflict, "demo_failed", "demo " + std::to_string(demo_id) + " failed extraction; upload it again", "demo");
    if (demo.status == storage::Status::done)
      if (auto existing = store.find_version(lib, skill, demo_id, sha256_hex(to_json(params).dump())))
        return json_response(http::status::ok, {{"version", version_view(store, *existing, false)}, {"job", nullptr}});
    app.require_job_capacity();
    const storage::JobRow job = store.enqueue_learn(demo_id, {lib, skill, to_json(params).dump()});
    app.jobs().notify();
    Response res = json_response(http::status::accepted, {{"version", nullptr}, {"job", job_view(job)}});
    res.headers["Location"] = "/v1/jobs/" + std::to_string(job.id);
    return res;
  });
  router.add(http::verb::get, "/v1/libraries/{lib}/skills/{skill}/versions", [&store](Request& r) {
    const auto page = page_of(QueryReader(r), true);
    Json items = Json::array();
    const auto rows = store.versions(lib_of(r), skill_of(r), page);
    // Every version's demos in one query: a page's numbers are consecutive (versions are never deleted one by one).
    const auto demos = rows.empty() ? std::map<std::int64_t, std::vector<std::int64_t>>{}
                                    : store.version_demos(r.param("lib"), r.param("skill"), rows.front().number, rows.back().number);
    for (const auto& v : rows) {
      const auto found = demos.find(v.number);
      items.push_back(version_view(v, false, found == demos.end() ? std::vector<std::int64_t>{} : found->second));
    }
    return json_response(http::status::ok, {{"versions", items}, {"next_after", next_after(rows, page, [](const auto& v) { return Json(v.number); })}});
  });
  router.add(http::verb::get, "/v1/libraries/{lib}/skills/{skill}/versions/{n}", [&store](Request& r) {
    const bool include = QueryReader(r).boolean("include_skill").value_or(false);
    // The tag is the body's own: the view carries more than the skill's digest (number, lineage,
    // created_at), and a library deleted and learned again reuses version numbers.
    Response res = json_response(http::status::ok, version_view(store, store.version(lib_of(r), skill_of(r), version_of(r)), include));
    const std::string etag = entity_tag({res.body});
    if (auto unchanged = not_modified(r, etag, false)) return *unchanged;
    set_cache_headers(res, etag, false);
    return res;
  });
  // What people say of a version: its description and tags, and whether it is archived (its
  // content never changes).
  router.add(http::verb::patch, "/v1/libraries/{lib}/skills/{skill}/versions/{n}", [&store](Request& r) {
    const std::string lib = lib_of(r), skill = skill_of(r);
    const std::int64_t n = version_of(r);
    const Json body = json_body(r);
    if (!body.is_object()) throw ApiError(http::status::bad_request, "invalid_json", "the body must be an object", "body");
    std::optional<std::string> description, tags;
    std::optional<bool> archived;
    for (const auto& [k, v] : body.items()) {
      if (k == "description")
        description = text_field(body, "description", "", 10000);
      else if (k == "tags")
        tags = Json(tags_field(v)).dump();
      else if (k == "archived" && v.is_boolean())
        archived = v.get<bool>();
      else if (k == "archived")
        throw ApiError(http::status::bad_request, "invalid_field", "archived must be true or false", k);
      else
        throw ApiError(http::status::bad_request, "invalid_field",
                       k + " cannot be changed (description, tags, archived): a version's content is immutable", k);
    }
    if (archived) store.set_archived(lib, skill, n, *archived);  // first: a refusal changes nothing
    store.update_version(lib, skill, n, description, tags);
    return json_response(http::status::ok, version_view(store, store.version(lib, skill, n), false));
  });
  router.add(http::verb::put, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", [&store](Request& r) {
    const std::string lib = lib_of(r), skill = skill_of(r), alias = r.param("alias");
    require_name(alias, "alias");
    const Json body = json_body(r);
    if (!body.is_object() || !body.contains("version"))
      throw ApiError(http::status::bad_request, "invalid_field", "version (an integer) is required", "version");
    store.set_alias(lib, skill, alias, positive_id(body["version"], "version"));
    return json_response(http::status::ok, {{"alias", alias}, {"version", store.resolve_alias(lib, skill, alias)}});
  });
  router.add(http::verb::get, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", [&store](Request& r) {
    const std::string lib = lib_of(r), skill = skill_of(r), alias = r.param("alias");
    require_name(alias, "alias");
    return json_response(http::status::ok, {{"alias", alias}, {"version", store.resolve_alias(lib, skill, alias)}});
  });
  router.add(http::verb::delete_, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", [&store](Request& r) {
    const std::string lib = lib_of(r), skill = skill_of(r);
    require_name(r.param("alias"), "alias");
    store.delete_alias(lib, skill, r.param("alias"));
    return Response{http::status::no_content, "application/json", "", {}};
  });
}

}  // namespace mimic::server
