#pragma once
// --server, --token and --cacert, shared by every command that talks to mimicd (defaults from
// MIMIC_SERVER, MIMIC_TOKEN and MIMIC_CACERT).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <memory>
#include <string>

#include "client/http/http_client.hpp"

namespace mimic::cli {

struct ServerOptions {
  std::string url = std::getenv("MIMIC_SERVER") ? std::getenv("MIMIC_SERVER") : "http://127.0.0.1:8080";
  std::string token = std::getenv("MIMIC_TOKEN") ? std::getenv("MIMIC_TOKEN") : "";
  std::string ca_file = std::getenv("MIMIC_CACERT") ? std::getenv("MIMIC_CACERT") : "";
  HttpClient client() const { return HttpClient(url, token, ca_file); }
};

inline std::shared_ptr<ServerOptions> add_server_options(CLI::App* cmd) {
  auto o = std::make_shared<ServerOptions>();
  cmd->add_option("--server", o->url, "mimicd URL (MIMIC_SERVER)")->capture_default_str();
  cmd->add_option("--token", o->token, "Bearer token (MIMIC_TOKEN)");
  cmd->add_option("--cacert", o->ca_file, "CA certificates (PEM) to trust for an https:// server (MIMIC_CACERT)")
      ->check(CLI::ExistingFile);
  return o;
}

// A subcommand of a listing (jobs show, skills set): the listing's own options and arguments fall
// through to it from the command line but mean nothing there, so they are refused (exit 2)
// rather than ignored. The server options are shared and stay.
inline void refuse_listing_options(const CLI::App* leaf) {
  const CLI::App* listing = leaf->get_parent();
  for (const CLI::Option* opt : listing->get_options()) {
    const std::string name = opt->get_name();
    if (opt->count() > 0 && name != "--server" && name != "--token" && name != "--cacert")
      throw CLI::ValidationError(name, "belongs to `mimic " + listing->get_name() + "`, not to `mimic " + listing->get_name() +
                                           " " + leaf->get_name() + "`");
  }
}

// "LIB/SKILL", optionally with ":N" (a version) or "@alias".
struct SkillRef {
  std::string library, skill, selector;  // selector: "&version=N", "&alias=A" or ""
  std::string version, alias;            // N or A as given (one of them, or neither)
  std::string path() const { return "/v1/libraries/" + url_encode(library) + "/skills/" + url_encode(skill); }
  // GET target of a trajectory from `start` to `goal` ("x,y,z") in `format`.
  std::string trajectory_query(const std::string& start, const std::string& goal, const std::string& format) const {
    return path() + "/trajectory?start=" + url_encode(start) + "&goal=" + url_encode(goal) + selector +
           "&format=" + url_encode(format);
  }
};
SkillRef parse_skill_ref(const std::string& text, bool allow_selector);
// The N of LIB/SKILL:N, a positive integer (InputError otherwise).
long long version_number(const SkillRef& ref);

}  // namespace mimic::cli
