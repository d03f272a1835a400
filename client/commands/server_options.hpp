#pragma once
// --server and --token, shared by every command that talks to mimicd (defaults from
// MIMIC_SERVER and MIMIC_TOKEN).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <memory>
#include <string>

#include "client/http/http_client.hpp"

namespace mimic::cli {

struct ServerOptions {
  std::string url = std::getenv("MIMIC_SERVER") ? std::getenv("MIMIC_SERVER") : "http://127.0.0.1:8080";
  std::string token = std::getenv("MIMIC_TOKEN") ? std::getenv("MIMIC_TOKEN") : "";
  HttpClient client() const { return HttpClient(url, token); }
};

inline std::shared_ptr<ServerOptions> add_server_options(CLI::App* cmd) {
  auto o = std::make_shared<ServerOptions>();
  cmd->add_option("--server", o->url, "mimicd URL (MIMIC_SERVER)")->capture_default_str();
  cmd->add_option("--token", o->token, "Bearer token (MIMIC_TOKEN)");
  return o;
}

// "LIB/SKILL", optionally with ":N" (a version) or "@alias".
struct SkillRef {
  std::string library, skill, selector;  // selector: "&version=N", "&alias=A" or ""
  std::string path() const { return "/v1/libraries/" + url_encode(library) + "/skills/" + url_encode(skill); }
  // GET target of a trajectory from `start` to `goal` ("x,y,z") in `format`.
  std::string trajectory_query(const std::string& start, const std::string& goal, const std::string& format) const {
    return path() + "/trajectory?start=" + url_encode(start) + "&goal=" + url_encode(goal) + selector +
           "&format=" + url_encode(format);
  }
};
SkillRef parse_skill_ref(const std::string& text, bool allow_selector);

}  // namespace mimic::cli
