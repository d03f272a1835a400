#pragma once
// The refusals both backends give for the library's rules, worded once.
#include <cstdint>
#include <string>

namespace mimic::storage {

inline std::string archived_version(const std::string& lib, const std::string& skill, std::int64_t n) {
  return "version " + std::to_string(n) + " of '" + lib + "/" + skill + "' is archived: no alias may point at it (unarchive it first)";
}

inline std::string aliased_version(const std::string& lib, const std::string& skill, std::int64_t n, const std::string& alias) {
  return "alias '" + alias + "' of '" + lib + "/" + skill + "' points at version " + std::to_string(n) +
         ": move or delete it before archiving the version";
}

inline std::string skill_being_learned(const std::string& lib, const std::string& skill, std::int64_t job) {
  return "job " + std::to_string(job) + " is learning a version of '" + lib + "/" + skill +
         "': cancel it or let it finish before deleting the skill";
}

}  // namespace mimic::storage
