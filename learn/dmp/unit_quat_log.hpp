#pragma once
// The log of a quaternion of (near) unit length, fast where a rollout step needs it.
//
// log(q) = atan2(|v|, w) / |v| * v, the short way (w >= 0). The orientation DMP takes one per
// step, on the chain of dependent operations that bounds a step's speed, and std::atan2 with the
// sqrt for |v| was a fifth of a step (docs/performance.md#rollout). For a half-angle below
// atan(0.66) (a rotation below 67 degrees, where a rollout spends nearly all of its steps)
// theta / |v| = atan(x) / |v| with x = |v| / w is a rational function of z = x^2 divided by w:
// no sqrt, no atan2, one division. The rational approximation of atan(x) / x - 1 on
// [0, 0.66] is Cephes' (S. L. Moshier, atan.c): relative error at most 2.3e-16 there, checked
// against std::atan2 by a test. Larger angles take std::atan2.
// Like std::atan2(|v|, w), the result does not depend on the quaternion's length.
#include <cmath>

#include "core/geometry/types.hpp"

namespace mimic {

inline Vec3 unit_quat_log(const Quat& q) {
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  const Vec3 v = sign * q.vec();
  const double w = sign * q.w();
  const double n2 = v.squaredNorm(), w2 = w * w;
  if (n2 < 1e-24) return v;  // log(q) ~ v near the identity
  if (n2 <= 0.4356 * w2) {   // x = |v| / w <= 0.66
    // P(z) and Q(z) at z = n2 / w2, times w2^4 and w2^5: homogeneous in (n2, w2), so one
    // division in all, at the end.
    const double w4 = w2 * w2, w6 = w4 * w2, w8 = w4 * w4, w10 = w8 * w2;
    const double p = (((-8.750608600031904122785e-1 * n2 - 1.615753718733365076637e1 * w2) * n2 -
                       7.500855792314704667340e1 * w4) * n2 - 1.228866684490136173410e2 * w6) * n2 -
                     6.485021904942025371773e1 * w8;
    const double qh = ((((n2 + 2.485846490142306297962e1 * w2) * n2 + 1.650270098316988542046e2 * w4) * n2 +
                       4.328810604912902668951e2 * w6) * n2 + 4.853903996359136964868e2 * w8) * n2 +
                     1.945506571482613964425e2 * w10;
    return (qh + n2 * p) / (qh * w) * v;  // atan(x) / |v| = (1 + z P / Q) / w
  }
  const double n = std::sqrt(n2);
  return std::atan2(n, w) / n * v;
}

}  // namespace mimic
