// mimic demos [show ID | delete ID | track ID] and mimic jobs [show ID | cancel ID]: the uploads on mimicd,
// their extracted tracks and the jobs that made them.
#include <cstdio>

#include "client/commands/commands.hpp"
#include "client/commands/server/server_calls.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/files.hpp"
#include "client/output.hpp"

namespace mimic::cli {
namespace {

using Json = nlohmann::json;

void print_demo(const Json& d) {
  std::printf("demo %lld: %s, %s, %lld/%lld frames%s%s\n", d["id"].get<long long>(), d["status"].get<std::string>().c_str(),
              d["format"].get<std::string>().c_str(), d["progress"]["frames_done"].get<long long>(),
              d["progress"]["frames_total"].get<long long>(), d["name"].get<std::string>().empty() ? "" : ", ",
              d["name"].get<std::string>().c_str());
  if (d.contains("report") && !d["report"].is_null()) std::printf("report %s\n", d["report"].dump().c_str());
  if (d.contains("error") && !d["error"].is_null()) std::printf("error %s\n", d["error"].dump().c_str());
}

void add_demos(CLI::App& app) {
  CLI::App* demos = app.add_subcommand("demos", "List the demos on mimicd; show, delete one, or fetch its track");
  auto server = add_server_options(demos);
  demos->callback([demos, server] {
    if (!demos->get_subcommands().empty()) return;
    HttpClient c = server->client();
    const Json list = all_pages(c, "/v1/demos", "demos", "");
    if (json_output()) return print_json({{"demos", list}});
    std::printf("%-6s %-8s %-6s %-8s %s\n", "id", "status", "format", "frames", "name");
    for (const Json& d : list)
      std::printf("%-6lld %-8s %-6s %-8lld %s\n", d["id"].get<long long>(), d["status"].get<std::string>().c_str(),
                  d["format"].get<std::string>().c_str(), d["progress"]["frames_total"].get<long long>(),
                  d["name"].get<std::string>().c_str());
  });

  auto id = std::make_shared<long long>(0);
  CLI::App* show = demos->add_subcommand("show", "A demo: status, progress, quality report, error");
  show->add_option("id", *id, "Demo id")->required()->check(CLI::PositiveNumber);
  show->callback([id, server] {
    HttpClient c = server->client();
    const Json d = call(c, "GET", "/v1/demos/" + std::to_string(*id));
    json_output() ? print_json(d) : print_demo(d);
  });

  CLI::App* del = demos->add_subcommand("delete", "Delete a demo (refused while a skill version depends on it)");
  del->add_option("id", *id, "Demo id")->required()->check(CLI::PositiveNumber);
  del->callback([id, server] {
    HttpClient c = server->client();
    call(c, "DELETE", "/v1/demos/" + std::to_string(*id));
    json_output() ? print_json({{"deleted", {{"demo", *id}}}}) : (void)std::printf("deleted demo %lld\n", *id);
  });

  struct TrackOptions {
    long long id = 0;
    std::string output, format;
  };
  auto t = std::make_shared<TrackOptions>();
  CLI::App* track = demos->add_subcommand("track", "The track extracted from a demo (JSON, CSV, or the paper's Fig. 4 as SVG)");
  track->add_option("id", t->id, "Demo id")->required()->check(CLI::PositiveNumber);
  track->add_option("-o,--output", t->output, "File to write (.json, .csv, .svg); default stdout");
  track->add_option("--format", t->format, "json, csv or svg (default from the file name, else json)");
  track->callback([t, server] {
    HttpClient c = server->client();
    const std::string format = !t->format.empty() ? t->format : format_from_name(t->output, "json");
    const HttpReply reply =
        HttpClient::expect_ok(c.request("GET", "/v1/demos/" + std::to_string(t->id) + "/track?format=" + url_encode(format)));
    write_output(t->output, reply.body);
  });
}

void add_jobs(CLI::App& app) {
  struct JobOptions {
    std::string state, kind;
    long long demo = 0, id = 0;
  };
  auto o = std::make_shared<JobOptions>();
  CLI::App* jobs = app.add_subcommand("jobs", "List the jobs on mimicd (extract and learn), oldest first; show or cancel one");
  auto server = add_server_options(jobs);
  jobs->add_option("--state", o->state, "queued, running, done or failed");
  jobs->add_option("--kind", o->kind, "extract or learn");
  jobs->add_option("--demo", o->demo, "The jobs of one demo");
  jobs->callback([jobs, o, server] {
    if (!jobs->get_subcommands().empty()) return;
    HttpClient c = server->client();
    std::string filter;
    if (!o->state.empty()) filter += "&state=" + url_encode(o->state);
    if (!o->kind.empty()) filter += "&kind=" + url_encode(o->kind);
    if (o->demo > 0) filter += "&demo=" + std::to_string(o->demo);
    const Json list = all_pages(c, "/v1/jobs", "jobs", filter);
    if (json_output()) return print_json({{"jobs", list}});
    std::printf("%-6s %-8s %-8s %-6s %s\n", "id", "kind", "state", "demo", "result");
    for (const Json& j : list) {
      std::string result;
      if (j["result_version"].is_number()) result = "v" + std::to_string(j["result_version"].get<long long>());
      if (j["error"].is_object()) result = j["error"].value("code", std::string("error")) + ": " + j["error"].value("message", std::string());
      std::printf("%-6lld %-8s %-8s %-6lld %s\n", j["id"].get<long long>(), j["kind"].get<std::string>().c_str(),
                  j["state"].get<std::string>().c_str(), j["demo"].get<long long>(), result.c_str());
    }
  });
  CLI::App* cancel = jobs->add_subcommand("cancel", "Cancel a queued job (a running one finishes)");
  cancel->add_option("id", o->id, "Job id")->required()->check(CLI::PositiveNumber);
  cancel->callback([cancel, o, server] {
    refuse_listing_options(cancel);
    HttpClient c = server->client();
    const Json j = call(c, "DELETE", "/v1/jobs/" + std::to_string(o->id));
    json_output() ? print_json(j) : (void)std::printf("cancelled job %lld\n", o->id);
  });
  CLI::App* show = jobs->add_subcommand("show", "A job: kind, state, attempts, result or error");
  show->add_option("id", o->id, "Job id")->required()->check(CLI::PositiveNumber);
  show->callback([show, o, server] {
    refuse_listing_options(show);
    HttpClient c = server->client();
    const Json j = call(c, "GET", "/v1/jobs/" + std::to_string(o->id));
    if (json_output()) return print_json(j);
    std::printf("job %lld: %s %s, demo %lld", j["id"].get<long long>(), j["kind"].get<std::string>().c_str(),
                j["state"].get<std::string>().c_str(), j["demo"].get<long long>());
    if (j["result_version"].is_number()) std::printf(", version %lld", j["result_version"].get<long long>());
    if (j["error"].is_object()) std::printf(", error %s", j["error"].dump().c_str());
    std::printf("\n");
  });
}

}  // namespace

void add_demo_commands(CLI::App& app) {
  add_demos(app);
  add_jobs(app);
}

}  // namespace mimic::cli
