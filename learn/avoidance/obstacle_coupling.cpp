#include "learn/avoidance/obstacle_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "learn/avoidance/clearance.hpp"

namespace mimic::avoidance {

ObstacleCoupling::ObstacleCoupling(const std::vector<Obstacle>& obstacles, const GripperShape& shape, double stiffness,
                                   CouplingGains gains)
    : obstacles_(&obstacles), shape_(&shape), gains_(gains), bound_(stiffness * CouplingGains::kMaxPull), reach_(shape.reach()) {
  scratch_.reserve(shape.parts.size() + 1);
}

Vec3 ObstacleCoupling::term(const CouplingState& s) const {
  const Vec3 raw = potential_term(s);
  if (!started_ || !(s.phase_time > last_phase_)) {
    filtered_ = raw;
  } else {
    // Exact for a term that changes linearly from the last call's to this one's (second order
    // in the step: nearly the same path at any sub-step size and time scale).
    const double h = s.phase_time - last_phase_, T = CouplingGains::kSmoothing;
    const double decay = std::exp(-h / T);
    const Vec3 ramp = (raw - last_raw_) / h;
    filtered_ = raw - T * ramp + decay * (filtered_ - last_raw_ + T * ramp);
  }
  started_ = true;
  last_phase_ = s.phase_time;
  last_raw_ = raw;
  return filtered_;
}

Vec3 ObstacleCoupling::potential_term(const CouplingState& s) const {
  const double speed = s.phase_velocity.norm();
  if (speed < 1e-9) return Vec3::Zero();
  Vec3 total = Vec3::Zero();
  for (const Obstacle& o : *obstacles_) {
    // Far off (even the shape's farthest corner): nothing to measure.
    if (point_distance(o, s.position).distance - reach_ - o.margin > CouplingGains::kInfluence) continue;
    const PointDistance d = shape_distance(*shape_, s.position, s.orientation, gripper_closed(s.gripper), o, scratch_);
    const double p_raw = d.distance - o.margin;
    if (p_raw > CouplingGains::kInfluence) continue;
    const Vec3& n = d.direction;
    const double approach = -s.phase_velocity.dot(n);
    if (approach <= 0) continue;  // moving away or alongside: Park's potential is zero there
    const double p = std::max(p_raw, CouplingGains::kMinDistance);
    const double cos_theta = approach / speed;
    // -grad U: the radial part lambda cos^b |v| / p^2 n, and the turning part
    // lambda b cos^(b-1) (v - (v.n) n) / p^2 (grad n of a point obstacle at the nearest point).
    // Faded out toward the edge of its influence (smoothstep), so it starts from zero.
    const double edge = std::clamp((CouplingGains::kInfluence - p_raw) / CouplingGains::kTaper, 0.0, 1.0);
    const double scale = gains_.lambda / (p * p) * edge * edge * (3 - 2 * edge);
    // The turning part without its component along the velocity: it steers and never speeds the
    // movement up (an obstacle under the path would otherwise push the motion on along it, past
    // the goal: the sideways part of the velocity there is the path's own direction).
    const Vec3 sideways = s.phase_velocity + approach * n;
    const Vec3 along = s.phase_velocity / speed;
    const Vec3 steer = sideways - sideways.dot(along) * along;
    total += scale * (std::pow(cos_theta, gains_.beta) * speed * n + gains_.beta * std::pow(cos_theta, gains_.beta - 1) * steer);
  }
  const double norm = total.norm();
  return norm > bound_ ? Vec3(total * (bound_ / norm)) : total;
}

void ObstacleCoupling::append_key(std::string& key) const {
  char buf[96];
  key.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "park:%.17g,%.17g,%.17g;", gains_.lambda, gains_.beta, bound_)));
  for (const Obstacle& o : *obstacles_) {
    key.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "%d,%.17g,%.17g,%.17g,", static_cast<int>(o.shape),
                                                           o.centre.x(), o.centre.y(), o.centre.z())));
    key.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,", o.half_extents.x(),
                                                           o.half_extents.y(), o.half_extents.z(), o.radius)));
    key.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g;", o.half_height, o.yaw, o.margin)));
  }
}

}  // namespace mimic::avoidance
