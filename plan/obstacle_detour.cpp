#include "plan/obstacle_detour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "core/obstacles/obstacle_extent.hpp"
#include "learn/avoidance/clearance.hpp"

namespace mimic::plan {
namespace {

// Unit phase: the shortest ramp a detour rises or falls over (its acceleration grows as the
// inverse square of it; the time scaling keeps any within the robot's limits).
constexpr double kMinRamp = 0.05;
// m: the bisection stops within this of the least height.
constexpr double kHeightTolerance = 1e-3;
// Heights scanned up to the bound before the bisection.
constexpr int kScan = 10;

// The heights of the obstacle's top and bottom (core/obstacles/obstacle_extent.hpp).
double top_of(const Obstacle& o) { return o.centre.z() + half_width(o, Vec3::UnitZ()); }
double bottom_of(const Obstacle& o) { return o.centre.z() - half_width(o, -Vec3::UnitZ()); }

// The clearance less the margin, and less half the path's step at the closest sample: the
// gripper's distance to an obstacle changes no faster than its point moves, so between that
// sample and its neighbours (where a time-scaled path's samples fall) the served path comes at
// most this much nearer.
// `closest`: where to look first (the last call's closest sample), so that the bound by the
// shape's reach skips most others at once (avoidance::clearances' minimum, found sooner).
double slack_of(const Trajectory& t, const Obstacle& o, const GripperShape& shape, std::size_t& closest,
                std::vector<OrientedBox>& boxes) {
  const double reach = shape.reach();
  const auto distance = [&](std::size_t k) {
    const TrajectorySample& s = t.samples[k];
    return avoidance::shape_distance(shape, s.position, s.orientation, gripper_closed(s.gripper), o, boxes).distance;
  };
  closest = std::min(closest, t.size() - 1);
  double best = distance(closest);
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k == closest || point_distance(o, t.samples[k].position).distance - reach >= best) continue;
    const double d = distance(k);
    if (d < best) best = d, closest = k;
  }
  double step = 0;
  if (closest > 0) step = std::max(step, (t.samples[closest].position - t.samples[closest - 1].position).norm());
  if (closest + 1 < t.size()) step = std::max(step, (t.samples[closest + 1].position - t.samples[closest].position).norm());
  return best - o.margin - 0.5 * step;
}

}  // namespace

DetourSearch find_detours(const Trajectory& path, double tau, const std::vector<Obstacle>& obstacles,
                          const GripperShape& shape, double spare, unsigned allowed) {
  DetourSearch out;
  const std::size_t n = path.size();
  Trajectory work = path, trial;
  std::vector<bool> detoured(obstacles.size(), false);
  std::vector<OrientedBox> boxes;
  const double u_first = path.samples.front().t / tau, u_last = std::min(1.0, path.samples.back().t / tau);
  for (;;) {
    const std::vector<avoidance::Clearance> c = avoidance::clearances(work, obstacles, shape);
    std::size_t worst = 0;
    for (std::size_t i = 1; i < c.size(); ++i)
      if (c[i].distance - obstacles[i].margin < c[worst].distance - obstacles[worst].margin) worst = i;
    out.worst_slack = c[worst].distance - obstacles[worst].margin;
    if (out.worst_slack >= spare || detoured[worst]) break;
    detoured[worst] = true;
    const Obstacle& o = obstacles[worst];
    // The sample of closest approach and the grip phase it lies in.
    std::size_t at = 0;
    while (at + 1 < n && work.samples[at].t < c[worst].t) ++at;
    const bool closed = gripper_closed(work.samples[at].gripper);
    std::size_t first = at, last = at;
    while (first > 0 && gripper_closed(work.samples[first - 1].gripper) == closed) --first;
    while (last + 1 < n && gripper_closed(work.samples[last + 1].gripper) == closed) ++last;
    // The detour is zero up to the phase's second sample and from its last but one (and at the
    // start and goal): the samples either side of a gripper change, at this time scale or a
    // slower one (whose samples either side of it lie within one step of it), are the plain
    // path's, so the object is picked and put where the plain path picks and puts it.
    avoidance::Detour d;
    d.begin = first > 0 ? work.samples[std::min(first + 1, last)].t / tau : u_first;
    d.end = last + 1 < n ? work.samples[last > first ? last - 1 : last].t / tau : u_last;
    if (d.end - d.begin < 2 * kMinRamp) break;
    // Full height over the samples that do not keep the margin and the spare.
    std::size_t near_first = at, near_last = at;
    double lowest_near = work.samples[at].position.z();
    for (std::size_t k = first; k <= last; ++k) {
      const TrajectorySample& s = work.samples[k];
      if (point_distance(o, s.position).distance - shape.reach() >= o.margin + spare) continue;
      if (avoidance::shape_distance(shape, s.position, s.orientation, closed, o, boxes).distance >= o.margin + spare) continue;
      near_first = std::min(near_first, k), near_last = std::max(near_last, k);
      lowest_near = std::min(lowest_near, s.position.z());
    }
    d.full = std::max(work.samples[near_first].t / tau, d.begin + kMinRamp);
    d.held = std::min(work.samples[near_last].t / tau, d.end - kMinRamp);
    if (d.full > d.held) d.full = d.held = std::clamp(work.samples[at].t / tau, d.begin + kMinRamp, d.end - kMinRamp);
    // The directions that clear: up, over the obstacle, and away from it across the path (the
    // separating direction less its part along the velocity). Across is level unless the
    // obstacle hangs above the gripper's point (its bottom higher): below the carry lies what the
    // request does not name and the task does (the surface the object is picked from and put on),
    // so a detour never pushes the gripper down toward it past an obstacle that stands on it.
    const TrajectorySample& s = work.samples[at];
    std::vector<Vec3> directions;
    if (allowed & detour_up) directions.push_back(Vec3::UnitZ());
    {
      const Vec3 away = avoidance::shape_distance(shape, s.position, s.orientation, closed, o, boxes).direction;
      const double speed = s.velocity.norm();
      Vec3 across = speed > 1e-9 ? Vec3(away - away.dot(s.velocity / speed) * (s.velocity / speed)) : away;
      if (bottom_of(o) <= s.position.z()) across.z() = 0;
      if ((allowed & detour_across) && across.norm() > 1e-6 && across.normalized().z() < 0.99)
        directions.push_back(across.normalized());
    }
    // Per direction, the least height that keeps the margin and the spare (else the margin,
    // between the samples too: slack_of), up to what moves the gripper's whole reach off the
    // obstacle (below): the first of kScan heights evenly up to that bound that keeps it, then a bisection below it (the slack need not grow with the
    // height all the way: a high detour rises fast, its samples far apart). The direction that
    // keeps the spare with the least height is taken, else the one that keeps the margin with
    // the least.
    std::size_t closest = at;
    const auto slack_at = [&](const Vec3& dir, double h) {
      trial = work;
      avoidance::Detour t = d;
      t.offset = h * dir;
      avoidance::apply_detours(trial, {t}, tau);
      return slack_of(trial, o, shape, closest, boxes);
    };
    std::optional<std::pair<int, double>> best;  // (keeps the spare, height) of the best direction
    for (const Vec3& dir : directions) {
      // Up: the gripper's whole reach above the obstacle's top from the lowest sample held;
      // across: off the obstacle's level extent from its axis. Beyond a height that already
      // keeps the spare the other way, nothing better.
      double bound = o.margin + spare + shape.reach() + (dir.z() > 0.99 ? std::max(0.0, top_of(o) - lowest_near) : level_radius(o));
      if (best && best->first) bound = std::min(bound, best->second);
      // Scanned upward until a height keeps the spare (all of them where none does).
      std::array<double, kScan + 1> scan{};
      int keeps_spare = 1;
      double want = spare;
      int lowest = 1;
      while (lowest <= kScan && (scan[lowest] = slack_at(dir, bound * lowest / kScan)) < want) ++lowest;
      if (lowest > kScan) {
        keeps_spare = 0, want = 0, lowest = 1;
        while (lowest <= kScan && scan[lowest] < want) ++lowest;
      }
      if (lowest > kScan) continue;
      double lo = bound * (lowest - 1) / kScan, hi = bound * lowest / kScan;
      while (hi - lo > kHeightTolerance) {
        const double mid = 0.5 * (lo + hi);
        (slack_at(dir, mid) >= want ? hi : lo) = mid;
      }
      if (!best || keeps_spare > best->first || (keeps_spare == best->first && hi < best->second)) {
        best = std::pair(keeps_spare, hi);
        d.offset = hi * dir;
      }
    }
    if (!best) break;
    d.obstacle = worst;
    avoidance::apply_detours(work, {d}, tau);
    out.detours.push_back(d);
  }
  if (out.detours.empty()) out.worst_slack = avoidance::worst_slack(avoidance::clearances(path, obstacles, shape), obstacles);
  return out;
}

}  // namespace mimic::plan
