#pragma once
// Shared by the fuzz harnesses: a scratch folder for the process (the readers under test take
// files, not bytes) and the one rule every harness states: the documented error type is the
// only way out. Anything else escaping (or a crash, hang or leak) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace mimic::fuzz {

// A fresh folder under $TMPDIR, removed at exit.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    std::string tmpl = (std::filesystem::temp_directory_path() / "mimic-fuzz-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    std::atexit([] { std::error_code ec; std::filesystem::remove_all(scratch(), ec); });
    return std::filesystem::path(tmpl);
  }();
  return dir;
}

inline void write_file(const std::filesystem::path& p, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  write_file(p, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// The expected errors, printed when MIMIC_FUZZ_VERBOSE is set: to see how deep a seed gets.
inline void expected(const std::exception& e) {
  static const bool verbose = std::getenv("MIMIC_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "expected error: %s\n", e.what());
}

}  // namespace mimic::fuzz
