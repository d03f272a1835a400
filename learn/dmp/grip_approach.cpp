#include "learn/dmp/grip_approach.hpp"

#include <algorithm>
#include <cmath>

#include "learn/dmp/rollout.hpp"
#include "learn/dmp/skill_model.hpp"

namespace mimic {
namespace {

// The demo rollout's samples per unit of phase: 8 mm apart at 1 m/s over a 2 s demo, fine enough
// for where a window begins and ends; the grip point itself is interpolated (hermite below).
constexpr double kSamplesPerUnit = 250;

// The phase time, walking from sample `from` by `step` (+1 or -1) up to phase `limit`, where the
// rollout first lies farther than `radius` from `c`; `limit` where it never does.
double leaves(const Trajectory& t, double inv_tau, std::size_t from, int step, double limit, const Vec3& c, double radius) {
  for (auto i = static_cast<std::ptrdiff_t>(from); i >= 0 && i < static_cast<std::ptrdiff_t>(t.samples.size()); i += step) {
    const TrajectorySample& s = t.samples[static_cast<std::size_t>(i)];
    const double u = s.t * inv_tau;
    if (step > 0 ? u >= limit : u <= limit) break;
    if ((s.position - c).norm() > radius) return u;
  }
  return limit;
}

// The position between two samples `dt` s apart, a share f of the way: cubic Hermite on their
// positions and velocities (exact to the rollout's own accuracy at this spacing).
Vec3 hermite(const TrajectorySample& a, const TrajectorySample& b, double f, double dt) {
  const double f2 = f * f, f3 = f2 * f;
  return (2 * f3 - 3 * f2 + 1) * a.position + (f3 - 2 * f2 + f) * dt * a.velocity + (3 * f2 - 2 * f3) * b.position +
         (f3 - f2) * dt * b.velocity;
}

}  // namespace

bool turns_path_at_grips(const LearnParams& p) {
  return p.formulation == Formulation::scaled && p.grip_approach == GripApproach::hand;
}

std::vector<GripNeighbourhood> find_grip_neighbourhoods(const SkillModel& model) {
  const Skill& sk = model.skill();
  std::vector<GripNeighbourhood> out;
  if (!turns_path_at_grips(sk.params)) return out;
  std::vector<double> events;
  for (const GripEvent& e : sk.grip_events)
    if (e.u > 0 && e.u < 1) events.push_back(e.u);
  if (events.empty()) return out;
  RolloutRequest r;
  r.dt = sk.tau / kSamplesPerUnit;
  r.continue_past_tau = false;
  r.max_samples = static_cast<std::size_t>(kSamplesPerUnit) + 2;
  const Trajectory demo = rollout(model, r);
  const double inv_tau = 1 / sk.tau;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const double u = events[i];
    const double lo = i > 0 ? 0.5 * (events[i - 1] + u) : 0;
    const double hi = i + 1 < events.size() ? 0.5 * (u + events[i + 1]) : 1;
    const auto k = std::min(static_cast<std::size_t>(u * kSamplesPerUnit), demo.samples.size() - 2);
    const Vec3 c = hermite(demo.samples[k], demo.samples[k + 1], u * kSamplesPerUnit - static_cast<double>(k), r.dt);
    GripNeighbourhood n;
    n.u = u;
    n.from_start = c - sk.start;
    // Full within the reach, back to zero by twice it; a ramp cut by the movement's ends or a
    // neighbouring event keeps at least half of what is left before the grip point.
    n.window.begin = leaves(demo, inv_tau, k, -1, lo, c, 2 * kGripReach);
    n.window.full = std::max(leaves(demo, inv_tau, k, -1, lo, c, kGripReach), n.window.begin + 0.5 * (u - n.window.begin));
    n.window.end = leaves(demo, inv_tau, k, +1, hi, c, 2 * kGripReach);
    n.window.held = std::min(leaves(demo, inv_tau, k, +1, hi, c, kGripReach), n.window.end - 0.5 * (n.window.end - u));
    if (n.window.begin < n.window.full && n.window.held < n.window.end) out.push_back(n);
  }
  return out;
}

void apply_grip_turn(TrajectorySample& s, const GripTurn& turn, double inv_tau) {
  const double theta = turn.axis_angle.norm();
  if (turn.weight.zero() || theta == 0) return;
  const Vec3 k = turn.axis_angle / theta;
  const Mat3 M = Eigen::AngleAxisd(turn.weight.w * theta, k).toRotationMatrix();
  const Vec3 w = (turn.weight.dw * inv_tau) * turn.axis_angle;
  const Vec3 a = (turn.weight.ddw * inv_tau * inv_tau) * turn.axis_angle;
  const Vec3 d = M * (s.position - turn.centre), v = M * s.velocity;
  s.position = turn.centre + d;
  s.acceleration = M * s.acceleration + 2 * w.cross(v) + a.cross(d) + w.cross(w.cross(d));
  s.velocity = v + w.cross(d);
}

}  // namespace mimic
