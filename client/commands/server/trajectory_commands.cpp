// mimic trajectory (one start/goal, the rollout options of mimic rollout) and mimic trajectories
// (a batch of requests from a JSON file, one version for all) from mimicd.

#include "client/commands/commands.hpp"
#include "client/commands/rollout_options.hpp"
#include "client/commands/server/server_calls.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/files.hpp"
#include "client/limits_summary.hpp"

#include <cstdio>
#include "core/error.hpp"

namespace mimic::cli {
namespace {

using Json = nlohmann::json;

void add_trajectory(CLI::App& app) {
  struct Options {
    std::string ref, output, format;
    RolloutOptions rollout;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("trajectory", "Fetch a trajectory of LIB/SKILL[:N|@alias] from mimicd");
  auto server = add_server_options(cmd);
  cmd->add_option("skill", o->ref, "LIB/SKILL, LIB/SKILL:N or LIB/SKILL@alias")->required();
  add_rollout_options(cmd, o->rollout, PointsNeeded::start_and_goal, true);
  cmd->add_option("-o,--output", o->output, "File to write (.json, .csv, .svg); default stdout");
  cmd->add_option("--format", o->format, "json, csv, msgpack or svg (default from the file name, else json)");
  cmd->callback([o, server] {
    HttpClient c = server->client();
    const SkillRef r = parse_skill_ref(o->ref, true);
    const std::string format = !o->format.empty() ? o->format : format_from_name(o->output, "json");
    const std::string target = r.trajectory_query(o->rollout.start, o->rollout.goal, format) + rollout_query(o->rollout);
    const HttpReply reply = HttpClient::expect_ok(c.request("GET", target));
    write_output(o->output, reply.body);
    // The limits in one line on stderr (a JSON reply holds them; a CSV's headers say the scaling).
    if (format == "json") {
      std::fprintf(stderr, "%s\n", limits_summary(reply.json()).c_str());
    } else if (const auto scale = reply.headers.find("x-mimic-time-scale"); scale != reply.headers.end()) {
      const auto binding = reply.headers.find("x-mimic-binding-limit");
      const auto within = reply.headers.find("x-mimic-within-limits");
      std::fprintf(stderr, "limits: %s; time scale %s%s\n",
                   within != reply.headers.end() && within->second == "true" ? "within every limit" : "PAST A LIMIT",
                   scale->second.c_str(), binding != reply.headers.end() ? (" (" + binding->second + ")").c_str() : "");
    }
  });
}

void add_trajectories(CLI::App& app) {
  struct Options {
    std::string ref, requests, output;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("trajectories", "Fetch trajectories for a batch of start/goal requests from one version");
  auto server = add_server_options(cmd);
  cmd->add_option("skill", o->ref, "LIB/SKILL, LIB/SKILL:N or LIB/SKILL@alias")->required();
  cmd->add_option("requests", o->requests,
                  "JSON file: a list of requests ({\"start\": [x,y,z], \"goal\": [x,y,z], ...}) or {\"requests\": [...]}")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "File to write (JSON); default stdout");
  cmd->callback([o, server] {
    const SkillRef r = parse_skill_ref(o->ref, true);
    const Json given = read_json_file(o->requests, "requests");
    Json body = given.is_array() ? Json{{"requests", given}} : given;
    if (!body.is_object() || !body.contains("requests"))
      throw InputError("requests", "must be a list of requests or an object with \"requests\"");
    if (!r.version.empty()) body["version"] = version_number(r);
    if (!r.alias.empty()) body["alias"] = r.alias;
    HttpClient c = server->client();
    write_output(o->output, call(c, "POST", r.path() + "/trajectories", body).dump() + "\n");
  });
}

}  // namespace

void add_trajectory_commands(CLI::App& app) {
  add_trajectory(app);
  add_trajectories(app);
}

}  // namespace mimic::cli
