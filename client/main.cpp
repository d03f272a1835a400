// mimic: the Mimic command line. Errors print as one line "mimic: ..." with a non-zero exit
// status that tells what failed (client/commands/commands.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "client/commands/commands.hpp"
#include "client/http/http_client.hpp"
#include "client/output.hpp"
#include "core/build_info.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mimic: learn robot skills from hand demonstrations"};
  app.set_version_flag("--version", "mimic " + mimic::build_info().version);
  app.require_subcommand(1);
  mimic::cli::add_json_flag(app);  // first: the subcommands inherit its fall-through
  mimic::cli::add_learn(app);
  mimic::cli::add_rollout(app);
  mimic::cli::add_hands(app);
  mimic::cli::add_track(app);
  mimic::cli::add_synth(app);
  mimic::cli::add_server_commands(app);
  mimic::cli::add_execute(app);
  mimic::cli::add_admin(app);
  mimic::cli::add_completion(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "mimic: %s (see mimic --help)\n", e.what());
    return 2;
  } catch (const mimic::cli::ServerError& e) {
    std::fprintf(stderr, "mimic: %s\n", e.what());
    return mimic::cli::kExitServerRefused;
  } catch (const mimic::cli::ConnectionError& e) {
    std::fprintf(stderr, "mimic: %s\n", e.what());
    return mimic::cli::kExitNoServer;
  } catch (const mimic::cli::ExitStatus& e) {
    std::fprintf(stderr, "mimic: %s\n", e.message.c_str());
    return e.code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimic: %s\n", e.what());
    return 1;
  }
  return 0;
}
