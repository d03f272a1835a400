#include <set>

#include "core/json/json_codec.hpp"
#include "core/json/json_reader.hpp"

namespace mimic {
using namespace json_detail;

Json to_json(const LearnParams& p) {
  Json j = {
      {"bases", p.bases},
      {"stiffness", p.stiffness},
      {"damping", p.damping_or_default()},
      {"alpha_s", p.alpha_s},
      {"formulation", to_string(p.formulation)},
      {"regression", to_string(p.regression)},
      {"ridge_lambda", p.ridge_lambda},
      {"integrator", to_string(p.integrator)},
      {"grasp_threshold", p.grasp_threshold ? Json(*p.grasp_threshold) : Json("auto")},
      {"grasp_measure", to_string(p.grasp_measure_or_default())},
      {"grasp_dwell", p.grasp_dwell},
      {"max_hand_speed", p.max_hand_speed},
      {"max_hand_angular_speed", p.max_hand_angular_speed},
      {"orientation", to_string(p.orientation)},
      {"orientation_follows", to_string(p.orientation_follows)},
      {"grip_approach", to_string(p.grip_approach)},
      {"max_gap", p.max_gap},
  };
  if (p.grasp_release_threshold) j["grasp_release_threshold"] = *p.grasp_release_threshold;
  // Unset: chosen by what is learned from (LearnParams); a learned skill records the value used.
  if (p.filter_window) j["filter_window"] = *p.filter_window;
  if (p.orientation_feature) j["orientation_feature"] = to_string(*p.orientation_feature);
  return j;
}

LearnParams learn_params_from_json(const Json& j, const LearnParams& base, const std::string& path) {
  if (!j.is_object()) throw InputError(path, "must be an object");
  LearnParams p = base;
  for (const auto& [key, value] : j.items()) {
    const std::string f = join(path, key);
    if (key == "bases") p.bases = integer(value, f);
    else if (key == "stiffness") p.stiffness = number(value, f);
    else if (key == "damping") p.damping = value.is_null() ? std::nullopt : std::optional(number(value, f));
    else if (key == "alpha_s") p.alpha_s = number(value, f);
    else if (key == "formulation") p.formulation = parse_formulation(string(value, f), f);
    else if (key == "regression") p.regression = parse_regression(string(value, f), f);
    else if (key == "ridge_lambda") p.ridge_lambda = number(value, f);
    else if (key == "integrator") p.integrator = parse_integrator(string(value, f), f);
    else if (key == "filter_window") p.filter_window = value.is_null() ? std::nullopt : std::optional(static_cast<int>(integer(value, f)));
    else if (key == "grasp_threshold") {
      if (value.is_string() && value.get<std::string>() != "auto")
        throw InputError(f, "must be a number (the grasp measure's unit) or \"auto\", got '" + value.get<std::string>() + "'");
      p.grasp_threshold = value.is_string() ? std::nullopt : std::optional(number(value, f));
    }
    else if (key == "grasp_measure")
      p.grasp_measure = value.is_null() ? std::nullopt : std::optional(parse_grasp_measure(string(value, f), f));
    else if (key == "grasp_dwell") p.grasp_dwell = number(value, f);
    else if (key == "max_hand_speed") p.max_hand_speed = number(value, f);
    else if (key == "max_hand_angular_speed") p.max_hand_angular_speed = number(value, f);
    else if (key == "grasp_release_threshold")
      p.grasp_release_threshold = value.is_null() ? std::nullopt : std::optional(number(value, f));
    else if (key == "orientation") p.orientation = parse_orientation_mode(string(value, f), f);
    else if (key == "orientation_follows") p.orientation_follows = parse_orientation_follows(string(value, f), f);
    else if (key == "grip_approach") p.grip_approach = parse_grip_approach(string(value, f), f);
    else if (key == "orientation_feature")
      p.orientation_feature = value.is_null() ? std::nullopt : std::optional(parse_orientation_feature(string(value, f), f));
    else if (key == "max_gap") p.max_gap = number(value, f);
    else throw InputError(f, "is not a learning parameter");
  }
  try {
    p.validate();
  } catch (const InputError& e) {
    throw InputError(join(path, e.field()), e.reason());
  }
  return p;
}

}  // namespace mimic
