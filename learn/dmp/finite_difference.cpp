#include "learn/dmp/finite_difference.hpp"

#include <algorithm>
#include <stdexcept>

namespace mimic {
namespace {

// Fornberg (1988): weights c[m][j] of the m-th derivative at z from points x[0..n).
void fornberg(double z, const double* x, std::size_t n, double c[3][5]) {
  double c1 = 1, c4 = x[0] - z;
  for (int m = 0; m < 3; ++m)
    for (std::size_t j = 0; j < n; ++j) c[m][j] = 0;
  c[0][0] = 1;
  for (std::size_t i = 1; i < n; ++i) {
    const int mn = static_cast<int>(std::min<std::size_t>(i, 2));
    double c2 = 1;
    const double c5 = c4;
    c4 = x[i] - z;
    for (std::size_t j = 0; j < i; ++j) {
      const double c3 = x[i] - x[j];
      c2 *= c3;
      if (j == i - 1) {
        for (int m = mn; m >= 1; --m) c[m][i] = c1 * (m * c[m - 1][i - 1] - c5 * c[m][i - 1]) / c2;
        c[0][i] = -c1 * c5 * c[0][i - 1] / c2;
      }
      for (int m = mn; m >= 1; --m) c[m][j] = (c4 * c[m][j] - m * c[m - 1][j]) / c3;
      c[0][j] = c4 * c[0][j] / c3;
    }
    c1 = c2;
  }
}

}  // namespace

Differentiator::Differentiator(std::span<const double> t) {
  const std::size_t n = t.size();
  if (n < 3) throw std::invalid_argument("Differentiator needs at least 3 samples");
  width_ = std::min<std::size_t>(5, n);
  first_.resize(n);
  d1_.resize(n);
  d2_.resize(n);
  const std::size_t half = width_ / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t f = std::clamp<std::size_t>(i < half ? 0 : i - half, 0, n - width_);
    first_[i] = f;
    double c[3][5];
    fornberg(t[i], t.data() + f, width_, c);
    for (std::size_t k = 0; k < 5; ++k) {
      d1_[i][k] = k < width_ ? c[1][k] : 0;
      d2_[i][k] = k < width_ ? c[2][k] : 0;
    }
  }
}

void Differentiator::apply(std::span<const double> x, std::span<double> out, int order) const {
  for (std::size_t i = 0; i < first_.size(); ++i)
    out[i] = at(i, order, [&](std::size_t k) { return x[k]; });
}

std::vector<Vec3> angular_velocities(const Differentiator& d, std::span<const Quat> q) {
  std::vector<Vec3> w(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    Quat dq;
    for (int c = 0; c < 4; ++c) dq.coeffs()[c] = d.at(i, 1, [&](std::size_t j) { return q[j].coeffs()[c]; });
    w[i] = 2 * (dq * q[i].conjugate()).vec();
  }
  return w;
}

}  // namespace mimic
