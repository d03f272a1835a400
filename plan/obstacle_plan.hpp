#pragma once
// Planning around the obstacles a request names (docs/obstacles.md): the plain rollout where it
// keeps every margin (the demonstration's shape, unchanged), else with detours over or around
// them (plan/obstacle_detour.hpp), else coupled with learn/avoidance's term, its strength the
// least of a fixed schedule that keeps every margin; then
// within the robot's limits as every plan is (plan/limited_rollout.hpp), and the clearance the
// served trajectory keeps from each obstacle measured on that trajectory itself.
#include <optional>
#include <string>
#include <vector>

#include "core/obstacles/gripper_shape.hpp"
#include "core/obstacles/obstacle.hpp"
#include "learn/avoidance/clearance.hpp"
#include "learn/avoidance/detour.hpp"
#include "robot/gripper_shape.hpp"
#include "robot/robot.hpp"

namespace mimic::plan {

struct ObstacleOptions {
  std::vector<Obstacle> obstacles;
  // obstacles_policy=best_effort: a path that keeps no margin is served (the best found) and
  // says so; strict (the default): it is refused, a 422 naming the obstacle.
  bool best_effort = false;
  // held_size: the held object's sides in the TCP frame (robot/gripper_shape.hpp), default the
  // paper's sponge; none: nothing held. Where in the grip it sits: robot/held_grip.hpp.
  std::optional<Vec3> held_size = robot::default_held_size();
};

// The values of obstacles_policy and held_size as every face names them; throws InputError.
bool obstacles_policy_best_effort(const std::optional<std::string>& policy);
std::optional<Vec3> held_size_of(const std::string& text, const std::string& field);

// The gripper that must clear them: the robot's (the Panda's without one), holding held_size
// wherever a grasp can hold it (robot/held_grip.hpp).
GripperShape gripper_shape_of(const ObstacleOptions& options, const robot::Robot* robot = nullptr);

// The coupling's strengths tried in order (lambda, m^2 per unit phase; 0: uncoupled).
const std::vector<double>& coupling_schedule();

struct AvoidanceOutcome {
  std::vector<avoidance::Clearance> clearances;  // of the served trajectory, per obstacle
  bool clear = false;   // every margin kept
  double lambda = 0;    // the coupling's strength the trajectory was made with (0: none)
  // The detours added to the (uncoupled) rollout, in its phase time (plan/obstacle_detour.hpp).
  std::vector<avoidance::Detour> detours;
};

// Where a strict request's path keeps no margin: the obstacle that comes nearest within it
// (field obstacles[i]) and a message naming it, its clearance, margin and time of closest
// approach. None when every margin is kept or the policy is best_effort.
struct ObstacleRefusal {
  std::string field, message;
};
std::optional<ObstacleRefusal> obstacle_refusal(const AvoidanceOutcome& a, const ObstacleOptions& options);

// The reply's "obstacles" member, after a comma: the policy, whether every margin is kept, the
// coupling's strength, and per obstacle its clearance, margin and time of closest approach;
// with detours, each one's obstacle and offset.
void append_obstacles_members(std::string& out, const AvoidanceOutcome& a, const ObstacleOptions& options);

}  // namespace mimic::plan
