#include "plan/obstacle_plan.hpp"

#include <charconv>

#include "core/error.hpp"

namespace mimic::plan {

bool obstacles_policy_best_effort(const std::optional<std::string>& policy) {
  if (!policy || *policy == "strict") return false;
  if (*policy == "best_effort") return true;
  throw InputError("obstacles_policy", "must be strict (the default: refuse a path that keeps no margin) or best_effort");
}

std::optional<Vec3> held_size_of(const std::string& text, const std::string& field) {
  if (text == "none") return std::nullopt;
  Vec3 v;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int a = 0; a < 3; ++a) {
    const auto [next, ec] = std::from_chars(p, end, v[a]);
    const bool last = a == 2;
    if (ec != std::errc() || (last ? next != end : (next == end || *next != ',')))
      throw InputError(field, "must be none or three sides sx,sy,sz in metres (the held object in the TCP frame)");
    p = last ? next : next + 1;
  }
  if (!v.allFinite() || v.minCoeff() <= 0 || v.maxCoeff() > 2)
    throw InputError(field, "each side must be in (0, 2] metres");
  return v;
}

const std::vector<double>& coupling_schedule() {
  static const std::vector<double> schedule = {0, 0.01, 0.03, 0.1, 0.3, 1.0};
  return schedule;
}

GripperShape gripper_shape_of(const ObstacleOptions& options, const robot::Robot* robot) {
  return robot::gripper_shape(robot ? robot->description : robot::panda_description(), options.held_size);
}

}  // namespace mimic::plan
