#pragma once
// How the scaled formulation maps the demonstration onto a new start and goal (docs/dmp.md).
//
// The DMP  tau^2 x'' = K (g - x) - D tau x' + T F(s) + r h(u)  follows
//   x(t) = x0 + T (x_d(t) - x0_d) + r b(u)
// exactly when F is the demo's forcing, because the system is linear: T is a similarity (a
// rotation times a scale, Koutras & Doulgeri 2020) taking the demo's start->goal vector onto the
// new one, and r b(u) is a minimum-jerk blend (b = 10u^3 - 15u^4 + 6u^5) of whatever T does not
// map, so the trajectory arrives at tau either way. Where the demo's start->goal vector is short
// beside its path (a loop, a wipe that comes back), its direction says nothing and a scale by it
// would blow the path up: T is then the identity and r carries the whole change of goal.
#include "core/geometry/types.hpp"

namespace mimic {

// Below this share of the demo's extent, the start->goal vector is too short to scale by.
inline constexpr double kMinGoalVectorShare = 0.2;

struct SpatialScaling {
  Mat3 transform = Mat3::Identity();  // T
  Vec3 residual = Vec3::Zero();       // r = (g - x0) - T (g_d - x0_d)
  // R, T's rotation (T = (|b| / |a|) R): what the orientation turns by with the path
  // (orientation_follows=path, docs/dmp.md). The identity where T is (a loop) or T = 0 (b = 0).
  Mat3 rotation = Mat3::Identity();
  // R's turn about the vertical alone (the heading of b less that of a; the identity where R is,
  // or where a or b is vertical): orientation_follows=heading.
  Mat3 heading = Mat3::Identity();
};

// demo_vector: g_d - x0_d; extent: the farthest the demo gets from its start; new_vector: g - x0.
SpatialScaling spatial_scaling(const Vec3& demo_vector, double extent, const Vec3& new_vector);

// The rotation taking the direction of a onto that of b that turns about the vertical (z) and
// then tilts, with no roll: the horizontal axis across a's direction stays horizontal, so a lift
// stays a lift for any new direction, including a demo sent back the way it came (a minimal
// rotation would turn a path near-opposite to a upside down). Where a or b is vertical (no
// heading), the smallest rotation.
Mat3 rotation_onto(const Vec3& a, const Vec3& b);

// The blend b(u) = 10u^3 - 15u^4 + 6u^5 that carries r: 0 at the start, 1 from u = 1 on.
inline double blend(double u) {
  if (u >= 1) return 1;
  if (u <= 0) return 0;
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

// The blend's share of the drive at phase time u (per metre of r): b'' + D b' - K (1 - b),
// derivatives by u; zero from u = 1 on.
inline double blend_drive(double u, double K, double D) {
  if (u >= 1) return 0;
  if (u <= 0) return -K;
  const double u2 = u * u;
  const double b = u2 * u * (10 - 15 * u + 6 * u2);
  const double b1 = 30 * u2 * (1 - 2 * u + u2);
  const double b2 = 60 * u * (1 - 3 * u + 2 * u2);
  return b2 + D * b1 - K * (1 - b);
}

}  // namespace mimic
