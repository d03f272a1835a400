#include "learn/avoidance/detour.hpp"

#include <cstdio>
#include <string>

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

void append_detours_key(std::string& key, const std::vector<Detour>& detours) {
  char buf[192];
  for (const Detour& d : detours)
    key.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "detour:%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g;", d.begin,
                                                           d.full, d.held, d.end, d.offset.x(), d.offset.y(), d.offset.z())));
}

}  // namespace mimic::avoidance
