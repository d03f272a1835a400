// The commands that talk to mimicd: their registration, skill references (LIB/SKILL[:N|@alias])
// and `mimic version`. Each family has its file: upload.cpp, demo_commands.cpp (demos, jobs),
// library_commands.cpp (libraries, skills, versions, alias, export, import),
// trajectory_commands.cpp (trajectory, trajectories), token_commands.cpp (tokens), ops_commands.cpp (status, metrics, openapi).
#include <cstdio>

#include "client/commands/commands.hpp"
#include "client/commands/server/server_calls.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/output.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"

namespace mimic::cli {

SkillRef parse_skill_ref(const std::string& text, bool allow_selector) {
  SkillRef r;
  std::string rest = text;
  const auto at = rest.find_first_of(":@");
  if (at != std::string::npos) {
    if (!allow_selector) throw InputError("skill", "expected LIB/SKILL, got '" + text + "'");
    const std::string sel = rest.substr(at + 1);
    if (sel.empty()) throw InputError("skill", "expected LIB/SKILL[:N|@alias], got '" + text + "'");
    r.selector = (rest[at] == ':' ? "&version=" : "&alias=") + url_encode(sel);
    (rest[at] == ':' ? r.version : r.alias) = sel;
    rest = rest.substr(0, at);
  }
  const auto slash = rest.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
    throw InputError("skill", "expected LIB/SKILL" + std::string(allow_selector ? "[:N|@alias]" : "") + ", got '" + text + "'");
  r.library = rest.substr(0, slash);
  r.skill = rest.substr(slash + 1);
  if (!r.version.empty()) version_number(r);  // the same typo refused the same way by every command
  return r;
}

long long version_number(const SkillRef& ref) {
  std::size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(ref.version, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != ref.version.size() || n < 1)
    throw InputError("skill", "the version of LIB/SKILL:N must be a positive integer, got '" + ref.version + "'");
  return n;
}

void add_version(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("version", "Print this client's version and the server's");
  auto server = add_server_options(cmd);
  cmd->callback([server] {
    const std::string client = build_info().version;
    if (!json_output()) {
      std::printf("mimic %s\n", client.c_str());
      std::fflush(stdout);
    }
    HttpClient c = server->client();
    const nlohmann::json v = call(c, "GET", "/v1/version");
    if (json_output()) return print_json({{"client", {{"name", "mimic"}, {"version", client}}}, {"server", v}, {"url", server->url}});
    std::printf("%s %s at %s (%s, %s)\n", v["name"].get<std::string>().c_str(), v["version"].get<std::string>().c_str(),
                server->url.c_str(), v["build_type"].get<std::string>().c_str(), v["compiler"].get<std::string>().c_str());
  });
}

void add_server_commands(CLI::App& app) {
  add_version(app);
  add_upload(app);
  add_demo_commands(app);
  add_library_commands(app);
  add_trajectory_commands(app);
  add_token_commands(app);
  add_ops_commands(app);
}

}  // namespace mimic::cli
