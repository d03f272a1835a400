#include "client/output.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace mimic::cli {
namespace {
bool json_flag = false;
}

void add_json_flag(CLI::App& app) {
  app.add_flag("--json", json_flag, "Print the result as one JSON document (for scripts)");
  app.fallthrough();  // `mimic demos --json` reaches the root's flag
}

bool json_output() { return json_flag; }

void print_json(const nlohmann::json& document) { std::printf("%s\n", document.dump(2).c_str()); }

Progress::Progress(std::string task) : task_(std::move(task)), terminal_(::isatty(STDERR_FILENO) != 0) {}

void Progress::update(std::uint64_t done, std::uint64_t total, const std::string& unit, const std::string& note) {
  std::fflush(stdout);  // what the command said so far comes before its progress
  if (total == 0) return;  // not known yet (curl asks before the size is set)
  const double share = static_cast<double>(done) / static_cast<double>(total);
  if (terminal_) {
    // At most ten redraws a second (curl reports every few kilobytes), and the last one.
    const auto now = std::chrono::steady_clock::now();
    if (done < total && note == last_note_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    last_note_ = note;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * std::min(share, 1.0));
    std::fprintf(stderr, "\r%-8s [%s%s] %llu/%llu %s %s   ", task_.c_str(), std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total), unit.c_str(), note.c_str());
    drawn_ = true;
    return;
  }
  // A line per tenth done, and one whenever the note (a job's state) changes.
  const int tenth = static_cast<int>(share * 10);
  if (tenth <= last_tenth_ && note == last_note_) return;
  last_tenth_ = std::max(last_tenth_, tenth);
  last_note_ = note;
  std::fprintf(stderr, "%s: %llu/%llu %s%s%s\n", task_.c_str(), static_cast<unsigned long long>(done),
               static_cast<unsigned long long>(total), unit.c_str(), note.empty() ? "" : " ", note.c_str());
}

void Progress::state(const std::string& note) {
  std::fflush(stdout);
  if (note == last_note_) return;
  last_note_ = note;
  if (terminal_) {
    std::fprintf(stderr, "\r%-8s %s   ", task_.c_str(), note.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s: %s\n", task_.c_str(), note.c_str());
  }
}

void Progress::finish() {
  if (terminal_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace mimic::cli
