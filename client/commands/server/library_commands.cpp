// The skill library on mimicd: libraries [create|show|delete], skills [show|set], versions
// [show|learn], alias, export, import.
#include <cstdio>

#include "client/commands/commands.hpp"
#include "client/commands/server/learn_params_arg.hpp"
#include "client/commands/server/server_calls.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/files.hpp"
#include "client/output.hpp"
#include "core/error.hpp"

namespace mimic::cli {
namespace {

using Json = nlohmann::json;

std::string library_path(const std::string& name) { return "/v1/libraries/" + url_encode(name); }

void print_skill_line(const Json& s) {
  std::string aliases;
  for (const auto& [a, v] : s["aliases"].items()) aliases += " " + a + "->" + std::to_string(v.get<long long>());
  std::printf("  %-24s latest v%s, %lld version(s)%s\n", s["name"].get<std::string>().c_str(),
              s["latest_version"].is_null() ? "-" : std::to_string(s["latest_version"].get<long long>()).c_str(),
              s["version_count"].get<long long>(), aliases.c_str());
}

void add_libraries(CLI::App& app) {
  CLI::App* libs = app.add_subcommand("libraries", "List the skill libraries on mimicd; create, show or delete one");
  auto server = add_server_options(libs);
  libs->callback([libs, server] {
    if (!libs->get_subcommands().empty()) return;
    HttpClient c = server->client();
    const Json all = all_pages(c, "/v1/libraries", "libraries");
    if (json_output()) return print_json({{"libraries", all}});
    for (const Json& l : all)
      std::printf("%-24s %s  %s\n", l["name"].get<std::string>().c_str(), l["created_at"].get<std::string>().c_str(),
                  l["description"].get<std::string>().c_str());
  });
  struct Options {
    std::string name, description;
  };
  auto o = std::make_shared<Options>();
  CLI::App* create = libs->add_subcommand("create", "Create a library");
  create->add_option("name", o->name, "Library name")->required();
  create->add_option("--description", o->description, "What it holds");
  create->callback([o, server] {
    HttpClient c = server->client();
    const Json lib = call(c, "POST", "/v1/libraries", {{"name", o->name}, {"description", o->description}});
    json_output() ? print_json(lib) : (void)std::printf("created library %s\n", lib["name"].get<std::string>().c_str());
  });
  CLI::App* show = libs->add_subcommand("show", "A library and its skills");
  show->add_option("name", o->name, "Library name")->required();
  show->callback([o, server] {
    HttpClient c = server->client();
    const Json lib = call(c, "GET", library_path(o->name));
    if (json_output()) return print_json(lib);
    std::printf("%s/  %s  %s\n", lib["name"].get<std::string>().c_str(), lib["created_at"].get<std::string>().c_str(),
                lib["description"].get<std::string>().c_str());
    for (const Json& s : lib["skills"]) print_skill_line(s);
  });
  CLI::App* del = libs->add_subcommand("delete", "Delete a library with all its skills, versions, aliases and tags");
  del->add_option("name", o->name, "Library name")->required();
  del->callback([o, server] {
    HttpClient c = server->client();
    call(c, "DELETE", library_path(o->name));
    json_output() ? print_json({{"deleted", {{"library", o->name}}}}) : (void)std::printf("deleted library %s\n", o->name.c_str());
  });
}

void add_skills(CLI::App& app) {
  struct Options {
    std::string library, ref, description, default_alias;
    std::vector<std::string> tags;
    bool no_default_alias = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* skills = app.add_subcommand("skills", "List libraries and their skills (or one library's); show, change or delete a skill");
  auto server = add_server_options(skills);
  skills->add_option("library", o->library, "Library name");
  skills->callback([skills, o, server] {
    if (!skills->get_subcommands().empty()) return;
    HttpClient c = server->client();
    std::vector<std::string> libs;
    if (!o->library.empty()) {
      libs.push_back(o->library);
    } else {
      for (const Json& l : all_pages(c, "/v1/libraries", "libraries")) libs.push_back(l["name"]);
    }
    Json all = Json::object();
    for (const std::string& name : libs) all[name] = all_pages(c, library_path(name) + "/skills", "skills");
    if (json_output()) return print_json({{"libraries", all}});
    for (const auto& [name, list] : all.items()) {
      if (o->library.empty()) std::printf("%s/\n", name.c_str());
      for (const Json& s : list) print_skill_line(s);
    }
  });
  CLI::App* show = skills->add_subcommand("show", "A skill: latest version, aliases, tags, description");
  show->add_option("skill", o->ref, "LIB/SKILL")->required();
  show->callback([show, o, server] {
    refuse_listing_options(show);
    HttpClient c = server->client();
    const Json s = call(c, "GET", parse_skill_ref(o->ref, false).path());
    if (json_output()) return print_json(s);
    std::printf("%s/%s: %s\n", s["library"].get<std::string>().c_str(), s["name"].get<std::string>().c_str(),
                s["description"].get<std::string>().c_str());
    print_skill_line(s);
    if (s["default_alias"].is_string())
      std::printf("  unpinned requests follow @%s\n", s["default_alias"].get<std::string>().c_str());
    for (const auto& [k, v] : s["tags"].items()) std::printf("  tag %s=%s\n", k.c_str(), v.get<std::string>().c_str());
  });
  CLI::App* set = skills->add_subcommand("set", "Change a skill's description, tags (--tag replaces them all) or default alias");
  set->add_option("skill", o->ref, "LIB/SKILL")->required();
  set->add_option("--description", o->description, "New description");
  set->add_option("--tag", o->tags, "KEY=VALUE (repeatable): the skill's tags, replaced as a whole");
  auto* default_alias = set->add_option("--default-alias", o->default_alias,
                                        "An alias of the skill that requests without :N or @alias follow");
  set->add_flag("--no-default-alias", o->no_default_alias, "Unpinned requests follow the latest version again")
      ->excludes(default_alias);
  set->callback([set, o, server] {
    refuse_listing_options(set);
    Json patch = Json::object();
    if (set->count("--description")) patch["description"] = o->description;
    if (set->count("--tag")) patch["tags"] = key_values(o->tags, "--tag");
    if (set->count("--default-alias")) patch["default_alias"] = o->default_alias;
    if (o->no_default_alias) patch["default_alias"] = nullptr;
    if (patch.empty()) throw InputError("skills set", "give --description, --tag, --default-alias or --no-default-alias");
    HttpClient c = server->client();
    const Json s = call(c, "PATCH", parse_skill_ref(o->ref, false).path(), patch);
    json_output() ? print_json(s) : (void)std::printf("updated %s\n", o->ref.c_str());
  });
  CLI::App* del = skills->add_subcommand("delete", "Delete a skill with its versions, aliases and tags (refused while a job learns it)");
  del->add_option("skill", o->ref, "LIB/SKILL")->required();
  del->callback([del, o, server] {
    refuse_listing_options(del);
    HttpClient c = server->client();
    call(c, "DELETE", parse_skill_ref(o->ref, false).path());
    json_output() ? print_json({{"deleted", {{"skill", o->ref}}}}) : (void)std::printf("deleted skill %s\n", o->ref.c_str());
  });
}

// One line for a version learned from several demos, one more per outlier.
void print_learned_from_demos(const std::string& ref, const Json& v) {
  const Json& q = v["quality"]["distribution"];
  std::printf("%s v%lld from %lld demos (%lld used): spread %.1f mm at mid-path, leave-one-out RMSE %.1f mm\n", ref.c_str(),
              v["number"].get<long long>(), q["demos"].get<long long>(), q["used"].get<long long>(),
              1000 * q["spread"]["middle"]["position"].get<double>(), 1000 * q["loo_rmse"].get<double>());
  const Json demos = v.value("demos", Json::array());  // this store's, by input index
  for (const Json& d : q["per_demo"])
    if (d["outlier"].get<bool>()) {
      const std::size_t i = d["index"].get<std::size_t>();
      const std::string which = i < demos.size() ? "demo " + std::to_string(demos[i].get<long long>()) : "input " + std::to_string(i);
      std::printf("outlier: %s: %s%s\n", which.c_str(), d["reason"].get<std::string>().c_str(), d["used"].get<bool>() ? "" : " (left out)");
    }
}

void add_versions(CLI::App& app) {
  struct Options {
    std::string ref, description;
    std::vector<long long> demos;
    std::vector<std::string> params, tags;
    bool skill_document = false, wait = false, archive = false, unarchive = false, exclude_outliers = false;
    int timeout = 600;
  };
  auto o = std::make_shared<Options>();
  CLI::App* versions = app.add_subcommand("versions", "List the versions of LIB/SKILL; show one; learn a new one on the server");
  auto server = add_server_options(versions);
  versions->add_option("skill", o->ref, "LIB/SKILL");
  versions->callback([versions, o, server] {
    if (!versions->get_subcommands().empty()) return;
    if (o->ref.empty()) throw InputError("skill", "give LIB/SKILL");
    HttpClient c = server->client();
    const Json list = all_pages(c, parse_skill_ref(o->ref, false).path() + "/versions", "versions");
    if (json_output()) return print_json({{"versions", list}});
    std::printf("%-4s %-6s %-12s %-12s %-24s %s\n", "v", "demo", "rmse_mm", "formulation", "created_at", "");
    for (const Json& v : list)
      std::printf("%-4lld %-6s %-12.4f %-12s %-24s %s\n", v["number"].get<long long>(),
                  v["demo"].is_null() ? "-" : std::to_string(v["demo"].get<long long>()).c_str(),
                  v["quality"].value("reproduction_rmse", 0.0) * 1000, v["params"].value("formulation", std::string("?")).c_str(),
                  v["created_at"].get<std::string>().c_str(), v.value("archived", false) ? "archived" : "");
  });
  CLI::App* show = versions->add_subcommand("show", "One version: params, quality, lineage, digest (--skill-document: the skill too)");
  show->add_option("version", o->ref, "LIB/SKILL:N")->required();
  show->add_flag("--skill-document", o->skill_document, "Include the skill document");
  show->callback([show, o, server] {
    refuse_listing_options(show);
    const SkillRef r = parse_skill_ref(o->ref, true);
    if (r.version.empty()) throw InputError("version", "give LIB/SKILL:N, got '" + o->ref + "'");
    HttpClient c = server->client();
    const Json v = call(c, "GET", r.path() + "/versions/" + std::to_string(version_number(r)) +
                                      (o->skill_document ? "?include_skill=true" : ""));
    if (json_output()) return print_json(v);
    std::printf("%s/%s v%lld from demo %s, digest %s\n", v["library"].get<std::string>().c_str(), v["skill"].get<std::string>().c_str(),
                v["number"].get<long long>(), v["demo"].is_null() ? "-" : std::to_string(v["demo"].get<long long>()).c_str(),
                v["digest"].get<std::string>().c_str());
    std::printf("params %s\nquality %s\n", v["params"].dump().c_str(), v["quality"].dump().c_str());
  });
  CLI::App* set = versions->add_subcommand("set", "Change a version's description or tags (--tag replaces them all), or archive it");
  set->add_option("version", o->ref, "LIB/SKILL:N")->required();
  set->add_option("--description", o->description, "New description");
  set->add_option("--tag", o->tags, "KEY=VALUE (repeatable): the version's tags, replaced as a whole");
  auto* archive = set->add_flag("--archive", o->archive,
                                "Archive it: served by number only, never the latest, no alias (refused while an alias points at it)");
  set->add_flag("--unarchive", o->unarchive, "Restore an archived version")->excludes(archive);
  set->callback([set, o, server] {
    refuse_listing_options(set);
    const SkillRef r = parse_skill_ref(o->ref, true);
    if (r.version.empty()) throw InputError("version", "give LIB/SKILL:N, got '" + o->ref + "'");
    Json patch = Json::object();
    if (set->count("--description")) patch["description"] = o->description;
    if (set->count("--tag")) patch["tags"] = key_values(o->tags, "--tag");
    if (o->archive || o->unarchive) patch["archived"] = o->archive;
    if (patch.empty()) throw InputError("versions set", "give --description, --tag, --archive or --unarchive");
    HttpClient c = server->client();
    const Json v = call(c, "PATCH", r.path() + "/versions/" + std::to_string(version_number(r)), patch);
    json_output() ? print_json(v) : (void)std::printf("updated %s\n", o->ref.c_str());
  });
  CLI::App* learn = versions->add_subcommand("learn", "Learn a new version of LIB/SKILL on the server from a demo, or from several");
  learn->add_option("skill", o->ref, "LIB/SKILL")->required();
  learn->add_option("--demo", o->demos, "The demo to learn from (repeat it: one version from several, docs/promp.md)")
      ->required()
      ->check(CLI::PositiveNumber);
  learn->add_flag("--exclude-outliers", o->exclude_outliers, "With several demos: learn without those flagged as outliers");
  learn->add_option("--param", o->params, "Learning parameter KEY=VALUE (repeatable), e.g. bases=40");
  learn->add_flag("--wait", o->wait, "Wait for the job and print the version");
  learn->add_option("--timeout", o->timeout, "Seconds to wait at most")->capture_default_str();
  learn->callback([learn, o, server] {
    refuse_listing_options(learn);
    HttpClient c = server->client();
    if (o->exclude_outliers && o->demos.size() < 2) throw InputError("--exclude-outliers", "needs several --demo");
    Json body = o->demos.size() > 1 ? Json{{"demos", o->demos}} : Json{{"demo", o->demos.front()}};
    if (o->exclude_outliers) body["exclude_outliers"] = true;
    if (!o->params.empty()) body["params"] = learn_params(o->params);
    const Json r = call(c, "POST", parse_skill_ref(o->ref, false).path() + "/versions", body);
    Json out = r;
    if (o->demos.size() > 1) {  // its job waited for (about half a second, the job's round trip), as upload --learn does
      out["version"] = learned_version(c, parse_skill_ref(o->ref, false).path(), r, o->timeout);
      if (!json_output()) print_learned_from_demos(o->ref, out["version"]);
    } else if (!r["version"].is_null()) {
      if (!json_output()) std::printf("%s v%lld exists already (same demo and parameters)\n", o->ref.c_str(), r["version"]["number"].get<long long>());
    } else if (!o->wait) {
      if (!json_output()) std::printf("learning %s: job %lld\n", o->ref.c_str(), r["job"]["id"].get<long long>());
    } else {
      const Json job = wait_for_job(c, r["job"]["id"].get<long long>(), o->timeout);
      out["learned"] = {{"skill", o->ref}, {"version", job["result_version"]}};
      if (!json_output()) std::printf("learned %s v%lld\n", o->ref.c_str(), job["result_version"].get<long long>());
    }
    if (json_output()) print_json(out);
  });
}

void add_alias(CLI::App& app) {
  struct Options {
    std::string ref, alias;
    long long version = 0;
    bool remove = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("alias", "Point ALIAS of LIB/SKILL at version N (without N: show it; --delete: remove it)");
  auto server = add_server_options(cmd);
  cmd->add_option("skill", o->ref, "LIB/SKILL")->required();
  cmd->add_option("alias", o->alias, "Alias, e.g. stable")->required();
  cmd->add_option("version", o->version, "Version number")->check(CLI::PositiveNumber);
  cmd->add_flag("--delete", o->remove, "Remove the alias");
  cmd->callback([o, server] {
    HttpClient c = server->client();
    const SkillRef r = parse_skill_ref(o->ref, false);
    const std::string path = r.path() + "/aliases/" + url_encode(o->alias);
    if (o->remove) {
      if (o->version > 0) throw InputError("--delete", "takes no version");
      call(c, "DELETE", path);
      json_output() ? print_json({{"deleted", {{"alias", o->alias}}}})
                    : (void)std::printf("%s/%s@%s removed\n", r.library.c_str(), r.skill.c_str(), o->alias.c_str());
      return;
    }
    const Json a = o->version > 0 ? call(c, "PUT", path, {{"version", o->version}}) : call(c, "GET", path);
    json_output() ? print_json(a)
                  : (void)std::printf("%s/%s@%s -> v%lld\n", r.library.c_str(), r.skill.c_str(), o->alias.c_str(),
                                      a["version"].get<long long>());
  });
}

void add_export_import(CLI::App& app) {
  struct Options {
    std::string library, output, file;
  };
  auto o = std::make_shared<Options>();
  CLI::App* ex = app.add_subcommand("export", "Export a library as one JSON document");
  auto export_server = add_server_options(ex);
  ex->add_option("library", o->library, "Library")->required();
  ex->add_option("-o,--output", o->output, "File to write; default stdout");
  ex->callback([o, export_server] {
    HttpClient c = export_server->client();
    write_output(o->output, HttpClient::expect_ok(c.request("GET", library_path(o->library) + "/export")).body);
  });
  CLI::App* im = app.add_subcommand("import", "Import a library from an export document");
  auto import_server = add_server_options(im);
  im->add_option("file", o->file, "Export document (JSON)")->required()->check(CLI::ExistingFile);
  im->callback([o, import_server] {
    HttpClient c = import_server->client();
    const Json imported = HttpClient::expect_ok(c.upload("/v1/libraries/import", o->file, "application/json")).json();
    json_output() ? print_json(imported) : (void)std::printf("imported library %s\n", imported["name"].get<std::string>().c_str());
  });
}

}  // namespace

void add_library_commands(CLI::App& app) {
  add_libraries(app);
  add_skills(app);
  add_versions(app);
  add_alias(app);
  add_export_import(app);
}

}  // namespace mimic::cli
