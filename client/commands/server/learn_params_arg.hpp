#pragma once
// --param KEY=VALUE (repeatable) as the learning parameters of a request body: a value that reads as
// a JSON scalar (40, 0.1, true) is that, any other a string (formulation=original).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mimic::cli {

nlohmann::json learn_params(const std::vector<std::string>& pairs);

}  // namespace mimic::cli
