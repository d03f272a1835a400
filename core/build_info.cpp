#include "core/build_info.hpp"

#include "core/skill.hpp"

namespace mimic {

const BuildInfo& build_info() {
#if defined(__clang__)
  static const std::string compiler = std::string("Clang ") + __clang_version__;
#elif defined(__GNUC__)
  static const std::string compiler = std::string("GCC ") + __VERSION__;
#else
  static const std::string compiler = "unknown";
#endif
  static const BuildInfo info{MIMIC_VERSION, MIMIC_BUILD_TYPE, compiler, kSkillSchemaVersion};
  return info;
}

}  // namespace mimic
