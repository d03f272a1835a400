#include "learn/dmp/orientation_spline.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/rotation.hpp"

namespace mimic {
namespace {

Quat exp_rv(const Vec3& rotation_vector) { return quat_exp(0.5 * rotation_vector); }
Vec3 log_rv(const Quat& q) { return 2 * quat_log(q); }

// The spline's value at knot k (s = 0 of segment k): C[k] Exp(5/6 d[k+1]) Exp(1/6 d[k+2]), with
// storage index k for C[k-1].
Quat at_knot(const std::vector<Quat>& c, std::size_t k) {
  const Vec3 d1 = log_rv(c[k].conjugate() * c[k + 1]), d2 = log_rv(c[k + 1].conjugate() * c[k + 2]);
  return c[k] * exp_rv(d1 * (5.0 / 6)) * exp_rv(d2 * (1.0 / 6));
}

// Solves A x = r for the vector analogue of the knot values, (c[k-1] + 4 c[k] + c[k+1]) / 6, with
// the clamped ends c[-1] = c[1], c[n] = c[n-2] (rows (4 c0 + 2 c1) / 6 and (2 c[n-2] + 4 c[n-1]) / 6).
void solve_knot_system(std::vector<Vec3>& x) {
  const std::size_t n = x.size();  // at least 2
  std::vector<double> sub(n, 1.0 / 6), diag(n, 4.0 / 6), sup(n, 1.0 / 6);
  sup[0] = 2.0 / 6;
  sub[n - 1] = 2.0 / 6;
  // Thomas algorithm.
  for (std::size_t i = 1; i < n; ++i) {
    const double m = sub[i] / diag[i - 1];
    diag[i] -= m * sup[i - 1];
    x[i] -= m * x[i - 1];
  }
  x[n - 1] /= diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = (x[i] - sup[i] * x[i + 1]) / diag[i];
}

}  // namespace

OrientationSpline::OrientationSpline(std::span<const double> u, std::span<const Quat> q) {
  const std::size_t n = q.size();
  u0_ = u.front();
  u1_ = u.back();
  const double step = (u1_ - u0_) / static_cast<double>(n - 1);
  inv_step_ = 1 / step;
  // The samples at even u, along the geodesics between the given ones.
  std::vector<Quat> p(n);
  std::size_t seg = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double uk = k + 1 == n ? u1_ : u0_ + step * static_cast<double>(k);
    while (seg + 2 < n && u[seg + 1] <= uk) ++seg;
    const double f = std::clamp((uk - u[seg]) / (u[seg + 1] - u[seg]), 0.0, 1.0);
    p[k] = f == 0 ? q[seg] : f == 1 ? q[seg + 1] : slerp(q[seg], q[seg + 1], f);
    p[k].normalize();
  }
  // Control points C[-1] .. C[n]: start at the samples, then Newton on the knot residuals.
  control_.resize(n + 2);
  for (std::size_t k = 0; k < n; ++k) control_[k + 1] = p[k];
  const auto clamp_ends = [&] {
    control_[0] = control_[n >= 2 ? 2 : 1];
    control_[n + 1] = control_[n >= 2 ? n - 1 : n];
  };
  clamp_ends();
  std::vector<Vec3> r(n);
  for (int iteration = 0; iteration < 50; ++iteration) {
    residual_ = 0;
    for (std::size_t k = 0; k < n; ++k) {
      r[k] = log_rv(at_knot(control_, k).conjugate() * p[k]);
      residual_ = std::max(residual_, r[k].norm());
    }
    if (residual_ < 1e-12) break;
    solve_knot_system(r);
    for (std::size_t k = 0; k < n; ++k) control_[k + 1] = (control_[k + 1] * exp_rv(r[k])).normalized();
    clamp_ends();
  }
  delta_.assign(n + 2, Vec3::Zero());
  for (std::size_t j = 1; j < n + 2; ++j) delta_[j] = log_rv(control_[j - 1].conjugate() * control_[j]);
}

void OrientationSpline::evaluate(double u, Quat& q, Vec3& omega_u, Vec3* alpha_u) const {
  const std::size_t segments = control_.size() - 3;  // n - 1
  if (!(u > u0_) || !(u < u1_)) {
    // At or beyond an end the curve rests at its end value (zero rates, as the clamped ends).
    const std::size_t k = !(u > u0_) ? 0 : segments;
    q = at_knot(control_, k);
    omega_u.setZero();
    if (alpha_u) alpha_u->setZero();
    return;
  }
  const double x = (u - u0_) * inv_step_;
  const std::size_t i = std::min(static_cast<std::size_t>(x), segments - 1);
  const double s = x - static_cast<double>(i), s2 = s * s, s3 = s2 * s;
  const double b[3] = {(5 + 3 * s - 3 * s2 + s3) / 6, (1 + 3 * s + 3 * s2 - 2 * s3) / 6, s3 / 6};
  const double db[3] = {0.5 * (1 - s) * (1 - s), 0.5 * (1 + 2 * s - 2 * s2), 0.5 * s2};
  const double ddb[3] = {s - 1, 1 - 2 * s, s};
  Quat r = control_[i];
  Vec3 w = Vec3::Zero(), a = Vec3::Zero();  // body frame, per unit of s
  for (int j = 0; j < 3; ++j) {
    const Vec3& d = delta_[i + 1 + static_cast<std::size_t>(j)];
    const Quat step = exp_rv(b[j] * d);
    r = r * step;
    const Quat back = step.conjugate();
    const Vec3 w_turned = back * w;
    w = w_turned + db[j] * d;
    if (alpha_u) a = back * a + w_turned.cross(db[j] * d) + ddb[j] * d;
  }
  q = r.normalized();
  omega_u = q * (w * inv_step_);
  if (alpha_u) *alpha_u = q * (a * (inv_step_ * inv_step_));
}

}  // namespace mimic
