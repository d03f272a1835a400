// mimic status, mimic metrics, mimic openapi: the operations endpoints of mimicd (liveness,
// readiness and build; Prometheus metrics; the API document).
#include <cstdio>

#include "client/commands/commands.hpp"
#include "client/commands/server/server_calls.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/files.hpp"
#include "client/output.hpp"

namespace mimic::cli {

void add_ops_commands(CLI::App& app) {
  CLI::App* status = app.add_subcommand("status", "Is mimicd live and ready (its database answers)? Its build");
  auto server = add_server_options(status);
  status->callback([server] {
    HttpClient c = server->client();
    const HttpReply live = c.request("GET", "/healthz");
    const HttpReply ready = c.request("GET", "/readyz");
    const nlohmann::json version = call(c, "GET", "/v1/version");
    const bool is_ready = ready.status == 200;
    if (json_output()) {
      print_json({{"live", live.status == 200}, {"ready", is_ready}, {"version", version}});
    } else {
      std::printf("%s %s at %s: %s, %s\n", version.value("name", std::string("mimicd")).c_str(),
                  version.value("version", std::string("?")).c_str(), server->url.c_str(),
                  live.status == 200 ? "live" : "not live", is_ready ? "ready" : "not ready");
    }
    // Not ready (draining, or its database does not answer): the server's refusal, as any other.
    if (!is_ready) HttpClient::expect_ok(ready);
  });

  auto metrics_server = add_server_options(app.add_subcommand("metrics", "mimicd's Prometheus metrics, as text"));
  app.get_subcommand("metrics")->callback([metrics_server] {
    HttpClient c = metrics_server->client();
    std::fputs(HttpClient::expect_ok(c.request("GET", "/metrics")).body.c_str(), stdout);
  });

  auto output = std::make_shared<std::string>();
  CLI::App* openapi = app.add_subcommand("openapi", "The API document mimicd serves (OpenAPI 3.1, JSON)");
  auto openapi_server = add_server_options(openapi);
  openapi->add_option("-o,--output", *output, "File to write; default stdout");
  openapi->callback([openapi_server, output] {
    HttpClient c = openapi_server->client();
    write_output(*output, HttpClient::expect_ok(c.request("GET", "/v1/openapi.json")).body + "\n");
  });
}

}  // namespace mimic::cli
