#pragma once
// Trajectory: what a skill rollout produces and the robot executes; a struct of arrays so the
// rollout fills preallocated columns without allocating.
#include <vector>

#include "core/geometry/types.hpp"

namespace mimic {

struct TrajectorySample {
  double t = 0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 angular_velocity = Vec3::Zero();  // world frame, rad/s
  double gripper = 0;                    // 1 closed, 0 open
};

struct Trajectory {
  std::vector<TrajectorySample> samples;
  bool reached_goal = false;  // position within goal tolerance at the last sample
  double goal_distance = 0;   // metres from the last position to the goal
  std::size_t size() const { return samples.size(); }
};

}  // namespace mimic
