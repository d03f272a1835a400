#pragma once
// The detours a plan adds where the rollout's own path does not keep an obstacle's margin
// (docs/obstacles.md#detours): for the obstacle that comes nearest, one smooth deformation
// (learn/avoidance/detour.hpp) within the grip phase the path passes it in (so the start, the
// goal, and the poses where the gripper closes and opens are untouched), holding its full
// height over the samples that come within the margin and the spare, in the direction that
// clears (up over an obstacle whose top is below the gripper's point there, else away from it
// across the path), its height the least that keeps the margin and the spare (a bisection on the
// clearance the plan reports: learn/avoidance/clearance.hpp). Then the next nearest, each
// obstacle at most once.
#include <vector>

#include "core/obstacles/gripper_shape.hpp"
#include "core/obstacles/obstacle.hpp"
#include "learn/avoidance/detour.hpp"

namespace mimic::plan {

struct DetourSearch {
  std::vector<avoidance::Detour> detours;  // empty: none helps (or none is needed)
  double worst_slack = 0;                  // m: the smallest clearance less its margin with them
};

// `path`: a rollout of the request at its own duration `tau` (s). `spare`: what each detour's
// height is chosen to keep beyond the margin; where no height up to the bound keeps it, the least
// that keeps the margin; where none does, no detour for that obstacle (and the search ends).
// `directions`: which a detour may take (where the arm cannot follow one, the other).
enum DetourDirections : unsigned { detour_up = 1, detour_across = 2, detour_any = 3 };
DetourSearch find_detours(const Trajectory& path, double tau, const std::vector<Obstacle>& obstacles,
                          const GripperShape& shape, double spare, unsigned directions = detour_any);

}  // namespace mimic::plan
