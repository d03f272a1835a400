#pragma once
// A C2 curve on the rotation group through a demonstration's orientation samples: the replayed
// profile (orientation=replay) continuous in angular velocity and angular acceleration, so a
// trajectory sampled at any dt has no jumps in either (a piecewise-geodesic profile turns at a
// constant rate between samples and jumps at each one: 145 rad/s^2 on the paper's demo).
//
// A uniform cumulative cubic B-spline on SO(3) (Kim, Kim & Shin 1995; the derivative recursion of
// Sommer et al. 2020): R(u) = C[i] Exp(b1(s) d[i+1]) Exp(b2(s) d[i+2]) Exp(b3(s) d[i+3]), d[j] the
// rotation vector from control point j-1 to j. Its control points are solved so that it passes
// through every sample (Newton on the knot residuals, a tridiagonal solve per step), with zero
// angular velocity at both ends (the movement starts and ends at rest, as the replay did). Samples
// at uneven times are first resampled onto even ones along the geodesics between them.
#include <span>
#include <vector>

#include "core/geometry/types.hpp"

namespace mimic {

class OrientationSpline {
 public:
  // u increasing (at least 2 samples), q unit quaternions, hemisphere-continuous.
  OrientationSpline(std::span<const double> u, std::span<const Quat> q);

  // Orientation at u (clamped to the samples' range), its world-frame angular velocity d/du
  // (rad per unit of u) and angular acceleration d^2/du^2. Zero rates outside the range.
  void evaluate(double u, Quat& q, Vec3& omega_u, Vec3* alpha_u = nullptr) const;

  double interpolation_error() const { return residual_; }  // rad, the largest at a sample

 private:
  double u0_ = 0, u1_ = 1, inv_step_ = 1;
  std::vector<Quat> control_;  // C[-1] .. C[n], stored from index 0
  std::vector<Vec3> delta_;    // delta_[j] = Log(C[j-1]^-1 C[j]) in storage indices (delta_[0] unused)
  double residual_ = 0;
};

}  // namespace mimic
