#pragma once
// A plateau in phase time u = t / tau: a weight that rises from 0 to 1 over [begin, full], is 1
// over [full, held] and falls back to 0 over [held, end], each ramp the C3 smoothstep
// S(s) = s^4 (35 - 84 s + 70 s^2 - 20 s^3). Its first three derivatives are zero at the ramps'
// ends, so what it weighs changes with continuous velocity, acceleration and jerk (a
// torque-controlled arm answers a step in either of the last two with a torque step) and is
// untouched outside [begin, end]. In phase time, a rollout made slower by a factor gets the same
// path. Detours (learn/avoidance/detour.hpp) and the grip approach (learn/dmp/grip_approach.hpp) weigh
// their deformations with it.
namespace mimic {

struct Plateau {
  double begin = 0, full = 0, held = 0, end = 0;  // phase times, begin <= full <= held <= end
  bool operator==(const Plateau&) const = default;
};

// The weight and its first two derivatives by phase time.
struct PlateauWeight {
  double w = 0, dw = 0, ddw = 0;
  bool zero() const { return w == 0 && dw == 0 && ddw == 0; }
};

PlateauWeight plateau_weight(const Plateau& p, double u);

}  // namespace mimic
