#pragma once
// The grip approached as the hand does (docs/dmp.md#grip-approach). The scaled formulation moves the
// demo onto a new start and goal by T = s R, R turning about the vertical and then tilting
// (learn/dmp/spatial_scaling.hpp), while the hand turns by W: nothing (orientation_follows=demo,
// the default), R's turn about the vertical (heading) or R (path). Away from the object that
// difference does no harm, but where the hand closes on the object, or sets it down, it brings the
// hand in at another angle to the object than the demo did (real task_2, a goal lower than the
// demo's: its open fingers came down 34 mm across for 34 along, where the demo came 23 across for
// 42 along, and landed on the sponge). So around each grip event the path is turned by W R^T
// about the point where the gripper closes or opens:
//   x'(t) = c + M(u) (x(t) - c),   M(u) = rotation by w(u) theta about k,   Rot(k, theta) = W R^T
// Where w = 1 the path is c + s W (x_d - x_d(u_grip)): the demo's approach turned as the hand is
// and scaled, so the hand meets the object as in the demo (for `demo`, the object lying as the
// demo's did; for `heading`, turned with the path over a level world). w is a plateau in phase time
// (learn/dmp/plateau.hpp): 1 while the demo's hand is within kGripReach of its grip point, 0 from
// twice that on, inside (0, 1) and cut halfway to a neighbouring grip event, so the start, the
// goal, the grip points and the path away from them are the plain rollout's. grip_approach=path
// turns it off.
#include <span>
#include <vector>

#include "core/geometry/types.hpp"
#include "core/learn_params.hpp"
#include "core/trajectory.hpp"
#include "learn/dmp/plateau.hpp"

namespace mimic {

class SkillModel;

// m: the reach of a hand about what it holds, the Panda hand's length from its fingertips to its
// flange (0.1034 m) and a human hand's from its fingertips to its wrist alike. Within it of the
// grip point, what the hand does is what it does to the object.
inline constexpr double kGripReach = 0.1;

struct GripNeighbourhood {
  double u = 0;     // the grip event's phase time
  Plateau window;   // where the turn weighs
  // The demo's own rollout there, from its start (x_d(u) - x0_d): the grip point of a rollout
  // for another start and goal is x0 + T from_start + r b(u), exactly (docs/dmp.md#scaled-exactly).
  Vec3 from_start = Vec3::Zero();
};

// Whether rollouts of a skill learned with these parameters turn the path near its grips: the
// scaled formulation (the only one that turns the path) with grip_approach=hand.
bool turns_path_at_grips(const LearnParams& p);

// The neighbourhoods of the skill's grip events inside the movement, from the model's rollout at
// its own start and goal. Empty where the skill does not turn them (grip_approach=path) or has no event.
std::vector<GripNeighbourhood> find_grip_neighbourhoods(const SkillModel& model);

// The turn of one rollout: c, theta k, and the plateau's weight at the sample's phase time.
struct GripTurn {
  Vec3 centre = Vec3::Zero();
  Vec3 axis_angle = Vec3::Zero();  // theta k, radians: W R^T
  PlateauWeight weight;
};

// Turns a sample's position, velocity and acceleration by the grip turn (`inv_tau`: 1 / tau, for
// the weight's time derivatives): v' = M v + w x M d, a' = M a + 2 w x M v + a_M x M d
// + w x (w x M d), d = x - c, w and a_M the turn's angular rate and acceleration.
void apply_grip_turn(TrajectorySample& s, const GripTurn& turn, double inv_tau);

}  // namespace mimic
