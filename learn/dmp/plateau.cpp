#include "learn/dmp/plateau.hpp"

namespace mimic {
namespace {

// The C3 smoothstep and its first two derivatives at s in [0, 1].
PlateauWeight smoothstep(double s) {
  const double s2 = s * s, r = 1 - s;
  return {s2 * s2 * (35 - 84 * s + 70 * s2 - 20 * s2 * s), 140 * s2 * s * r * r * r, 420 * s2 * r * r * (1 - 2 * s)};
}

}  // namespace

PlateauWeight plateau_weight(const Plateau& p, double u) {
  if (u <= p.begin || u >= p.end) return {};
  if (u < p.full) {
    const double span = p.full - p.begin;
    const PlateauWeight s = smoothstep((u - p.begin) / span);
    return {s.w, s.dw / span, s.ddw / (span * span)};
  }
  if (u <= p.held) return {1, 0, 0};
  const double span = p.end - p.held;
  const PlateauWeight s = smoothstep((p.end - u) / span);
  return {s.w, -s.dw / span, s.ddw / (span * span)};
}

}  // namespace mimic
