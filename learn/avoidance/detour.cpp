#include "learn/avoidance/detour.hpp"

namespace mimic::avoidance {
namespace {

// The C3 smoothstep and its first two derivatives at s in [0, 1].
DetourWeight smoothstep(double s) {
  const double s2 = s * s, r = 1 - s;
  return {s2 * s2 * (35 - 84 * s + 70 * s2 - 20 * s2 * s), 140 * s2 * s * r * r * r, 420 * s2 * r * r * (1 - 2 * s)};
}

}  // namespace

DetourWeight detour_weight(const Detour& d, double u) {
  if (u <= d.begin || u >= d.end) return {};
  if (u < d.full) {
    const double span = d.full - d.begin;
    const DetourWeight s = smoothstep((u - d.begin) / span);
    return {s.w, s.dw / span, s.ddw / (span * span)};
  }
  if (u <= d.held) return {1, 0, 0};
  const double span = d.end - d.held;
  const DetourWeight s = smoothstep((d.end - u) / span);
  return {s.w, -s.dw / span, s.ddw / (span * span)};
}

void apply_detours(Trajectory& t, const std::vector<Detour>& detours, double tau) {
  const double inv_tau = 1 / tau;
  for (const Detour& d : detours) {
    for (TrajectorySample& s : t.samples) {
      const DetourWeight w = detour_weight(d, s.t * inv_tau);
      if (w.w == 0 && w.dw == 0 && w.ddw == 0) continue;
      s.position += w.w * d.offset;
      s.velocity += (w.dw * inv_tau) * d.offset;
      s.acceleration += (w.ddw * inv_tau * inv_tau) * d.offset;
    }
  }
}

}  // namespace mimic::avoidance
