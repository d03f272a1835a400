// Commands that talk to mimicd: version, upload, demos, jobs, skills, versions, alias, trajectory, export, import.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>
#include <unistd.h>

#include "client/commands/commands.hpp"
#include "client/commands/rollout_options.hpp"
#include "client/commands/server_options.hpp"
#include "client/files.hpp"
#include "core/build_info.hpp"

namespace mimic::cli {

SkillRef parse_skill_ref(const std::string& text, bool allow_selector) {
  SkillRef r;
  std::string rest = text;
  const auto at = rest.find_first_of(":@");
  if (at != std::string::npos) {
    if (!allow_selector) throw std::runtime_error("expected LIB/SKILL, got '" + text + "'");
    const std::string sel = rest.substr(at + 1);
    if (sel.empty()) throw std::runtime_error("expected LIB/SKILL[:N|@alias], got '" + text + "'");
    r.selector = (rest[at] == ':' ? "&version=" : "&alias=") + url_encode(sel);
    rest = rest.substr(0, at);
  }
  const auto slash = rest.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
    throw std::runtime_error("expected LIB/SKILL" + std::string(allow_selector ? "[:N|@alias]" : "") + ", got '" + text + "'");
  r.library = rest.substr(0, slash);
  r.skill = rest.substr(slash + 1);
  return r;
}

namespace {

using Json = nlohmann::json;

std::string content_type_of(const std::string& path, const std::string& format) {
  const std::string f = !format.empty() ? format : path.ends_with(".json") ? "json" : "csv";
  return f == "json" ? "application/json" : f == "csv" ? "text/csv" : "application/octet-stream";
}

void progress_bar(const Json& demo) {
  if (!::isatty(STDERR_FILENO)) return;
  const auto done = demo["progress"]["frames_done"].get<long long>();
  const auto total = demo["progress"]["frames_total"].get<long long>();
  const int width = 30;
  const int filled = total > 0 ? static_cast<int>(width * done / total) : 0;
  std::fprintf(stderr, "\r[%s%s] %lld/%lld frames  %s   ", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total,
               demo["status"].get<std::string>().c_str());
}

Json wait_for_job(HttpClient& c, long long job_id, int timeout_s, bool show_demo) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    const Json job = HttpClient::expect_ok(c.request("GET", "/v1/jobs/" + std::to_string(job_id))).json();
    if (show_demo)
      progress_bar(HttpClient::expect_ok(c.request("GET", "/v1/demos/" + std::to_string(job["demo"].get<long long>()))).json());
    const std::string state = job["state"];
    if (state == "done" || state == "failed") {
      if (show_demo && ::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
      if (state == "failed")
        throw ServerError("job " + std::to_string(job_id) + " failed: " + job["error"].value("message", std::string("?")));
      return job;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  throw ServerError("job " + std::to_string(job_id) + " did not finish within " + std::to_string(timeout_s) + " s");
}

void add_upload(CLI::App& app) {
  struct Options {
    std::string file, learn, name, format;
    std::vector<std::string> params;
    bool wait = false;
    int timeout = 600;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("upload", "Upload a recording to mimicd (optionally learning a skill)");
  auto server = add_server_options(cmd);
  cmd->add_option("file", o->file, "Recording: trajectory CSV or hand_track/demonstration JSON")->required()->check(CLI::ExistingFile);
  cmd->add_option("--learn", o->learn, "Learn LIB/SKILL when extraction succeeds");
  cmd->add_option("--name", o->name, "Name of the demo");
  cmd->add_option("--format", o->format, "csv or json (default from the file name)");
  cmd->add_option("--param", o->params, "Learning parameter KEY=VALUE (repeatable), e.g. bases=40");
  cmd->add_flag("--wait", o->wait, "Wait for extraction (and learning), showing progress");
  cmd->add_option("--timeout", o->timeout, "Seconds to wait at most")->capture_default_str();
  cmd->callback([o, server] {
    HttpClient c = server->client();
    std::string target = "/v1/demos?format=" + std::string(content_type_of(o->file, o->format) == "application/json" ? "json" : "csv");
    if (!o->name.empty()) target += "&name=" + url_encode(o->name);
    if (!o->learn.empty()) {
      const SkillRef ref = parse_skill_ref(o->learn, false);
      target += "&learn=" + url_encode(ref.library) + "/" + url_encode(ref.skill);
    }
    for (const std::string& kv : o->params) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw std::runtime_error("--param must be KEY=VALUE, got '" + kv + "'");
      target += "&" + url_encode(kv.substr(0, eq)) + "=" + url_encode(kv.substr(eq + 1));
    }
    const Json created = HttpClient::expect_ok(c.upload(target, o->file, content_type_of(o->file, o->format))).json();
    const long long demo = created["demo"]["id"], job = created["job"]["id"];
    std::printf("demo %lld (job %lld)%s\n", demo, job,
                created["reused"].get<bool>() ? ": the same upload as before, reused"
                : created["recording"]["already_stored"].get<bool>() ? ", recording already stored" : "");
    if (!o->wait) return;
    const Json extract = wait_for_job(c, job, o->timeout, true);
    const Json d = HttpClient::expect_ok(c.request("GET", "/v1/demos/" + std::to_string(demo))).json();
    std::printf("demo %lld done: %s\n", demo, d["report"].dump().c_str());
    if (!extract["next_job"].is_null()) {
      const Json learned = wait_for_job(c, extract["next_job"].get<long long>(), o->timeout, false);
      std::printf("learned %s v%lld\n", o->learn.c_str(), learned["result_version"].get<long long>());
    }
  });
}

void add_listing(CLI::App& app) {
  CLI::App* demos = app.add_subcommand("demos", "List the demos on mimicd");
  auto s1 = add_server_options(demos);
  demos->callback([s1] {
    HttpClient c = s1->client();
    long long after = 0;
    std::printf("%-6s %-8s %-6s %-8s %s\n", "id", "status", "format", "frames", "name");
    for (;;) {
      const Json page = HttpClient::expect_ok(c.request("GET", "/v1/demos?limit=1000&after=" + std::to_string(after))).json();
      for (const Json& d : page["demos"])
        std::printf("%-6lld %-8s %-6s %-8lld %s\n", d["id"].get<long long>(), d["status"].get<std::string>().c_str(),
                    d["format"].get<std::string>().c_str(), d["progress"]["frames_total"].get<long long>(),
                    d["name"].get<std::string>().c_str());
      if (page["next_after"].is_null()) break;
      after = page["next_after"];
    }
  });

  struct JobOptions {
    std::string state, kind;
    long long demo = 0;
  };
  auto jo = std::make_shared<JobOptions>();
  CLI::App* jobs = app.add_subcommand("jobs", "List the jobs on mimicd (extract and learn), oldest first");
  auto sj = add_server_options(jobs);
  jobs->add_option("--state", jo->state, "queued, running, done or failed");
  jobs->add_option("--kind", jo->kind, "extract or learn");
  jobs->add_option("--demo", jo->demo, "The jobs of one demo");
  jobs->callback([sj, jo] {
    HttpClient c = sj->client();
    std::string filter;
    if (!jo->state.empty()) filter += "&state=" + url_encode(jo->state);
    if (!jo->kind.empty()) filter += "&kind=" + url_encode(jo->kind);
    if (jo->demo > 0) filter += "&demo=" + std::to_string(jo->demo);
    std::printf("%-6s %-8s %-8s %-6s %s\n", "id", "kind", "state", "demo", "result");
    long long after = 0;
    for (;;) {
      const Json page =
          HttpClient::expect_ok(c.request("GET", "/v1/jobs?limit=1000&after=" + std::to_string(after) + filter)).json();
      for (const Json& j : page["jobs"]) {
        std::string result;
        if (j["result_version"].is_number()) result = "v" + std::to_string(j["result_version"].get<long long>());
        if (j["error"].is_object()) result = j["error"].value("code", std::string("error")) + ": " + j["error"].value("message", std::string());
        std::printf("%-6lld %-8s %-8s %-6lld %s\n", j["id"].get<long long>(), j["kind"].get<std::string>().c_str(),
                    j["state"].get<std::string>().c_str(), j["demo"].get<long long>(), result.c_str());
      }
      if (page["next_after"].is_null()) break;
      after = page["next_after"];
    }
  });

  auto lib = std::make_shared<std::string>();
  CLI::App* skills = app.add_subcommand("skills", "List libraries, or the skills of one");
  auto s2 = add_server_options(skills);
  skills->add_option("library", *lib, "Library name");
  skills->callback([s2, lib] {
    HttpClient c = s2->client();
    std::vector<std::string> libs;
    if (!lib->empty()) {
      libs.push_back(*lib);
    } else {
      const Json all = HttpClient::expect_ok(c.request("GET", "/v1/libraries")).json();
      for (const Json& l : all["libraries"]) libs.push_back(l["name"]);
    }
    for (const std::string& name : libs) {
      const Json skills_json = HttpClient::expect_ok(c.request("GET", "/v1/libraries/" + url_encode(name) + "/skills")).json();
      if (lib->empty()) std::printf("%s/\n", name.c_str());
      for (const Json& s : skills_json["skills"]) {
        std::string aliases;
        for (const auto& [a, v] : s["aliases"].items()) aliases += " " + a + "->" + std::to_string(v.get<long long>());
        std::printf("  %-24s latest v%s, %lld version(s)%s\n", s["name"].get<std::string>().c_str(),
                    s["latest_version"].is_null() ? "-" : std::to_string(s["latest_version"].get<long long>()).c_str(),
                    s["version_count"].get<long long>(), aliases.c_str());
      }
    }
  });

  auto ref = std::make_shared<std::string>();
  CLI::App* versions = app.add_subcommand("versions", "List the versions of LIB/SKILL");
  auto s3 = add_server_options(versions);
  versions->add_option("skill", *ref, "LIB/SKILL")->required();
  versions->callback([s3, ref] {
    HttpClient c = s3->client();
    const SkillRef r = parse_skill_ref(*ref, false);
    const Json list = HttpClient::expect_ok(c.request("GET", r.path() + "/versions")).json();
    std::printf("%-4s %-6s %-12s %-12s %s\n", "v", "demo", "rmse_mm", "formulation", "created_at");
    for (const Json& v : list["versions"])
      std::printf("%-4lld %-6s %-12.4f %-12s %s\n", v["number"].get<long long>(),
                  v["demo"].is_null() ? "-" : std::to_string(v["demo"].get<long long>()).c_str(),
                  v["quality"].value("reproduction_rmse", 0.0) * 1000, v["params"].value("formulation", std::string("?")).c_str(),
                  v["created_at"].get<std::string>().c_str());
  });
}

void add_alias(CLI::App& app) {
  struct Options {
    std::string ref, alias;
    long long version = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("alias", "Point ALIAS of LIB/SKILL at version N (without N: show it)");
  auto server = add_server_options(cmd);
  cmd->add_option("skill", o->ref, "LIB/SKILL")->required();
  cmd->add_option("alias", o->alias, "Alias, e.g. stable")->required();
  cmd->add_option("version", o->version, "Version number")->check(CLI::PositiveNumber);
  cmd->callback([o, server] {
    HttpClient c = server->client();
    const SkillRef r = parse_skill_ref(o->ref, false);
    const std::string path = r.path() + "/aliases/" + url_encode(o->alias);
    long long version = o->version;
    if (version > 0)
      HttpClient::expect_ok(c.request("PUT", path, Json{{"version", version}}.dump()));
    else
      version = HttpClient::expect_ok(c.request("GET", path)).json()["version"].get<long long>();
    std::printf("%s/%s@%s -> v%lld\n", r.library.c_str(), r.skill.c_str(), o->alias.c_str(), version);
  });
}

void add_trajectory(CLI::App& app) {
  struct Options {
    std::string ref, output, format;
    RolloutOptions rollout;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("trajectory", "Fetch a trajectory of LIB/SKILL[:N|@alias] from mimicd");
  auto server = add_server_options(cmd);
  cmd->add_option("skill", o->ref, "LIB/SKILL, LIB/SKILL:N or LIB/SKILL@alias")->required();
  add_rollout_options(cmd, o->rollout, true);
  cmd->add_option("-o,--output", o->output, "File to write (.json, .csv); default stdout");
  cmd->add_option("--format", o->format, "json, csv or msgpack (default from the file name, else json)");
  cmd->callback([o, server] {
    HttpClient c = server->client();
    const SkillRef r = parse_skill_ref(o->ref, true);
    const std::string format = o->format.empty() ? (o->output.ends_with(".csv") ? "csv" : "json") : o->format;
    const std::string target = r.trajectory_query(o->rollout.start, o->rollout.goal, format) + rollout_query(o->rollout);
    const HttpReply reply = HttpClient::expect_ok(c.request("GET", target));
    if (o->output.empty() || o->output == "-")
      std::cout << reply.body;
    else
      write_file_atomically(o->output, reply.body);
  });
}

void add_export_import(CLI::App& app) {
  auto lib = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* ex = app.add_subcommand("export", "Export a library as one JSON document");
  auto s1 = add_server_options(ex);
  ex->add_option("library", *lib, "Library")->required();
  ex->add_option("-o,--output", *out, "File to write; default stdout");
  ex->callback([s1, lib, out] {
    HttpClient c = s1->client();
    const HttpReply reply = HttpClient::expect_ok(c.request("GET", "/v1/libraries/" + url_encode(*lib) + "/export"));
    if (out->empty() || *out == "-")
      std::cout << reply.body;
    else
      write_file_atomically(*out, reply.body);
  });
  auto file = std::make_shared<std::string>();
  CLI::App* im = app.add_subcommand("import", "Import a library from an export document");
  auto s2 = add_server_options(im);
  im->add_option("file", *file, "Export document (JSON)")->required()->check(CLI::ExistingFile);
  im->callback([s2, file] {
    HttpClient c = s2->client();
    const Json imported = HttpClient::expect_ok(c.upload("/v1/libraries/import", *file, "application/json")).json();
    std::printf("imported library %s\n", imported["name"].get<std::string>().c_str());
  });
}

}  // namespace

void add_version(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("version", "Print this client's version and the server's");
  auto server = add_server_options(cmd);
  cmd->callback([server] {
    std::printf("mimic %s\n", build_info().version.c_str());
    std::fflush(stdout);
    HttpClient c = server->client();
    const Json v = HttpClient::expect_ok(c.request("GET", "/v1/version")).json();
    std::printf("%s %s at %s (%s, %s)\n", v["name"].get<std::string>().c_str(), v["version"].get<std::string>().c_str(),
                server->url.c_str(), v["build_type"].get<std::string>().c_str(), v["compiler"].get<std::string>().c_str());
  });
}

void add_server_commands(CLI::App& app) {
  add_version(app);
  add_upload(app);
  add_listing(app);
  add_alias(app);
  add_trajectory(app);
  add_export_import(app);
}

}  // namespace mimic::cli
