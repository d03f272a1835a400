#pragma once
// The mimic CLI's subcommands. Each add_* registers one on the app; the callback runs it and
// throws on failure (main prints one line and exits non-zero).
#include <CLI/CLI.hpp>
#include <string>

namespace mimic::cli {

// Exit status: 0 done; 1 bad input (InputError, files); 2 bad usage (the command line);
// 3 the task ran and failed (ExitStatus: a failed job, a failed execution); 4 the server refused
// (ServerError: an HTTP error); 5 no server answered (ConnectionError). docs/cli.md lists them.
inline constexpr int kExitTaskFailed = 3, kExitServerRefused = 4, kExitNoServer = 5;

// A command that ran but whose outcome is a failure (a failed task): its own exit status, so
// scripts tell it from bad input (1) and bad usage (2).
struct ExitStatus {
  int code;
  std::string message;
};

void add_learn(CLI::App& app);
void add_rollout(CLI::App& app);
// hands: MediaPipe Hands on images (JSON, overlays).
void add_hands(CLI::App& app);
// track: RGB-D recording -> hand track (offline extraction).
void add_track(CLI::App& app);
// synth: synthesized RGB-D demonstrations with ground truth.
void add_synth(CLI::App& app);
// version, upload, demos, jobs, libraries, skills, versions, alias, trajectory, trajectories,
// export, import (talk to mimicd; server_commands.cpp registers them all).
void add_server_commands(CLI::App& app);
void add_upload(CLI::App& app);
void add_demo_commands(CLI::App& app);
void add_library_commands(CLI::App& app);
void add_trajectory_commands(CLI::App& app);
void add_token_commands(CLI::App& app);
// status, metrics, openapi: the operations endpoints.
void add_ops_commands(CLI::App& app);
// completion: a bash completion script made from the commands themselves.
void add_completion(CLI::App& app);
// execute: a trajectory on the simulated Panda (sim/).
void add_execute(CLI::App& app);
// admin migrate: skill libraries copied between stores (SQLite data folder, PostgreSQL).
void add_admin(CLI::App& app);

}  // namespace mimic::cli
