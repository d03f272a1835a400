#pragma once
// The mimic CLI's subcommands. Each add_* registers one on the app; the callback runs it and
// throws on failure (main prints one line and exits non-zero).
#include <CLI/CLI.hpp>
#include <string>

namespace mimic::cli {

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
// upload, demos, skills, versions, alias, trajectory, export, import (talk to mimicd).
void add_server_commands(CLI::App& app);
// execute: a trajectory on the simulated Panda (sim/).
void add_execute(CLI::App& app);

}  // namespace mimic::cli
