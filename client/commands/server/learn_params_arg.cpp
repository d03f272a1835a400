#include "client/commands/server/learn_params_arg.hpp"

#include "client/commands/server/server_calls.hpp"

namespace mimic::cli {

nlohmann::json learn_params(const std::vector<std::string>& pairs) {
  nlohmann::json out = key_values(pairs, "--param");
  for (auto& [key, value] : out.items()) {
    const nlohmann::json parsed = nlohmann::json::parse(value.get<std::string>(), nullptr, false);
    if (!parsed.is_discarded() && !parsed.is_object() && !parsed.is_array()) value = parsed;
  }
  return out;
}

}  // namespace mimic::cli
