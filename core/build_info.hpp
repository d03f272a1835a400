#pragma once
// What this build is: the release (the project's version in CMakeLists.txt), how it was built, and
// the document versions it reads and writes. `mimic --version`, `mimicd --version`,
// GET /v1/version and the mimic_build_info metric all say the same.
#include <string>

namespace mimic {

struct BuildInfo {
  std::string version;     // "0.1.0"
  std::string build_type;  // CMAKE_BUILD_TYPE ("Release", "Debug", ...)
  std::string compiler;    // "GCC 12.2.0"
  int skill_schema_version = 0;
};

const BuildInfo& build_info();

}  // namespace mimic
