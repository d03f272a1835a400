#pragma once
// How a command reports: text lines for a person, or with --json (on any command) one JSON
// document on stdout for a script. Progress goes to stderr either way: a bar on a terminal,
// a plain line now and then otherwise (a log file or a CI job).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace mimic::cli {

// Registers --json on the root; subcommands take it too (mimic demos --json).
void add_json_flag(CLI::App& app);
bool json_output();
void print_json(const nlohmann::json& document);

// Progress of one task on stderr ("upload", "extract"): a bar redrawn in place on a terminal,
// else a line at each tenth done and at each change of the note.
class Progress {
 public:
  explicit Progress(std::string task);
  ~Progress() { finish(); }  // an error line after a bar starts on a line of its own
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void update(std::uint64_t done, std::uint64_t total, const std::string& unit, const std::string& note = "");
  // A task without a count (a learn job): its state, shown when it changes.
  void state(const std::string& note);
  void finish();

 private:
  std::string task_;
  bool terminal_;
  std::chrono::steady_clock::time_point last_draw_{};
  int last_tenth_ = -1;
  std::string last_note_;
  bool drawn_ = false;
};

}  // namespace mimic::cli
