#pragma once
// A coupling term: what a DMP adds to its transformation system while it integrates, from the
// state it is in (obstacle avoidance, learn/avoidance/; docs/dmp.md#coupling-terms):
//   tau v' = K (g - x) - D v + c(t) + coupling(x, v, ...),   tau x' = v.
// It sees the state in phase units (v = tau x', as the DMP's own), and gives a term in the
// transformation system's units, so a coupled rollout slowed down by a factor (time scaling,
// robot/limited_trajectory.hpp) follows the same path. The rollout holds it over each sub-step
// (evaluated at the step's start), and without one nothing it computes changes.
#include <string>

#include "core/geometry/types.hpp"

namespace mimic {

struct CouplingState {
  double phase_time = 0;  // t / tau
  Vec3 position, phase_velocity;  // x, tau x'
  Vec3 goal;
  Quat orientation;       // the last emitted sample's (the served gripper frame)
  double gripper = 0;     // the last emitted sample's (1 closed)
};

class Coupling {
 public:
  virtual ~Coupling() = default;
  virtual Vec3 term(const CouplingState& state) const = 0;
  // Appends the text that identifies this coupling's every parameter (plan memos key on it).
  virtual void append_key(std::string& key) const = 0;
};

}  // namespace mimic
