#pragma once
// A trajectory that starts and ends at rest in acceleration as well as velocity: its first and
// last stretch re-timed (a C2 time warp), so a robot takes it without an acceleration step.
//
// A DMP starts at rest but with the acceleration its spring and forcing give at once (2 m/s^2
// for the example skill: an acceleration step, which a torque-controlled Panda answers with a
// torque step of ~8 Nm in one millisecond, 8x its torque-rate limit), and it stops within its
// goal tolerance still moving a few mm/s. Slowing the whole movement to cure its two ends would
// cost a factor of ~3 in time. Instead the served time t runs ahead of the movement's own time
// s near the ends: over the first T_in, s' = 3r^2 - 2r^3 (r = t / T_in) rises from 0 to 1 with
// s'' zero at both ends, so velocity s' x' and acceleration s'^2 x'' + s'' x' start at zero and
// join the movement smoothly (x, x', x'' continuous); the last T_out mirrors it. Each end takes
// T / 2 longer than the movement did there. Between the rollout's own samples the movement is
// read by quintic Hermite interpolation (position, velocity, acceleration; orientation by slerp).
#include "core/trajectory.hpp"

namespace mimic::robot {

struct Ease {
  bool in = true;   // ease the start (a trajectory that starts at rest)
  bool out = true;  // ease the end (a whole movement, not a segment of one)
  double time = 0.2;  // s of served time each end takes, at most; 0: none
};

// In place; the samples must be evenly spaced (a rollout's). The eased stretches are a whole
// number of sample steps, at most `time` and at most a tenth of the trajectory each. Returns the
// seconds each end added.
struct Eased {
  double start = 0, end = 0;
};
Eased ease_ends(Trajectory& trajectory, const Ease& ease);

}  // namespace mimic::robot
