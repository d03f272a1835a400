// mimic tokens [create NAME --scope S | revoke ID]: the API tokens of a mimicd started with
// --token (each call needs an admin token: --token or MIMIC_TOKEN).
#include <cstdio>

#include "client/commands/commands.hpp"
#include "client/commands/server/server_calls.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/output.hpp"

namespace mimic::cli {
namespace {

using Json = nlohmann::json;

std::string text(const Json& j, const char* key) { return j[key].is_string() ? j[key].get<std::string>() : "-"; }

}  // namespace

void add_token_commands(CLI::App& app) {
  CLI::App* tokens = app.add_subcommand("tokens", "List the API tokens of mimicd (needs an admin token); create or revoke one");
  auto server = add_server_options(tokens);
  tokens->callback([tokens, server] {
    if (!tokens->get_subcommands().empty()) return;
    HttpClient c = server->client();
    const Json list = call(c, "GET", "/v1/tokens")["tokens"];
    if (json_output()) return print_json({{"tokens", list}});
    std::printf("%-12s %-6s %-24s %-24s %s\n", "id", "scope", "created", "revoked", "name");
    for (const Json& t : list)
      std::printf("%-12s %-6s %-24s %-24s %s\n", text(t, "id").c_str(), text(t, "scope").c_str(),
                  text(t, "created_at").c_str(), text(t, "revoked_at").c_str(), text(t, "name").c_str());
  });

  struct CreateOptions {
    std::string name, scope;
  };
  auto o = std::make_shared<CreateOptions>();
  CLI::App* create = tokens->add_subcommand("create", "Issue a token; its secret is printed once (the server keeps only its hash)");
  create->add_option("name", o->name, "Who or what holds it (e.g. robot-3)")->required();
  create->add_option("--scope", o->scope, "read, write or admin")->required()->check(CLI::IsMember({"read", "write", "admin"}));
  create->callback([o, server] {
    HttpClient c = server->client();
    const Json t = call(c, "POST", "/v1/tokens", {{"name", o->name}, {"scope", o->scope}});
    if (json_output()) return print_json(t);
    std::printf("%s\n", t["token"].get<std::string>().c_str());
    std::fprintf(stderr, "token %s (%s, %s): keep it now, it is not shown again\n", text(t, "id").c_str(),
                 text(t, "scope").c_str(), text(t, "name").c_str());
  });

  auto id = std::make_shared<std::string>();
  CLI::App* revoke = tokens->add_subcommand("revoke", "Revoke a token (at once on this instance, within 5 s on others)");
  revoke->add_option("id", *id, "Token id (the 12 hex digits after mimic_, as `mimic tokens` lists it)")->required();
  revoke->callback([id, server] {
    HttpClient c = server->client();
    call(c, "DELETE", "/v1/tokens/" + url_encode(*id));
    json_output() ? print_json({{"revoked", {{"token", *id}}}}) : (void)std::printf("revoked token %s\n", id->c_str());
  });
}

}  // namespace mimic::cli
