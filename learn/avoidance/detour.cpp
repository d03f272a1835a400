#include "learn/avoidance/detour.hpp"

namespace mimic::avoidance {

DetourWeight detour_weight(const Detour& d, double u) { return plateau_weight({d.begin, d.full, d.held, d.end}, u); }

void apply_detours(Trajectory& t, const std::vector<Detour>& detours, double tau) {
  const double inv_tau = 1 / tau;
  for (const Detour& d : detours) {
    for (TrajectorySample& s : t.samples) {
      const DetourWeight w = detour_weight(d, s.t * inv_tau);
      if (w.zero()) continue;
      s.position += w.w * d.offset;
      s.velocity += (w.dw * inv_tau) * d.offset;
      s.acceleration += (w.ddw * inv_tau * inv_tau) * d.offset;
    }
  }
}

}  // namespace mimic::avoidance
