#include "learn/dmp/basis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mimic {

Basis::Basis(int count, double alpha_s) : alpha_s_(alpha_s), centres_(count), widths_(count) {
  for (int i = 0; i < count; ++i)
    centres_[i] = std::exp(-alpha_s * static_cast<double>(i) / (count - 1));
  // Half height midway to the next centre: exp(-h (d / 2)^2) = 1/2  =>  h = 4 ln 2 / d^2.
  for (int i = 0; i < count; ++i) {
    const double d = i + 1 < count ? centres_[i] - centres_[i + 1] : centres_[i - 1] - centres_[i];
    widths_[i] = 4 * std::numbers::ln2 / (d * d);
  }
}

double Basis::phase(double u) const { return std::exp(-alpha_s_ * u); }

void Basis::activations(double s, double* out) const {
  for (int i = 0; i < size(); ++i) {
    const double d = s - centres_[i];
    out[i] = std::exp(-widths_[i] * d * d);
  }
}

// The normalized shapes only depend on ratios of activations, so every exponent is taken relative
// to the smallest one: no underflow far from all centres (past the last one, u > 1), and
// neighbours more than e^-60 below the largest are skipped.
namespace {
constexpr double kNegligible = 60;
double smallest_exponent(const Eigen::VectorXd& c, const Eigen::VectorXd& h, double s) {
  double m = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < c.size(); ++i) m = std::min(m, h[i] * (s - c[i]) * (s - c[i]));
  return m;
}
}  // namespace

// On Eigen arrays: its exp runs four lanes at a time (AVX2), and the fit calls this for every
// row and RK4 midpoint (most of a fit's time).
void Basis::shape(double s, double* out) const {
  Eigen::Map<Eigen::ArrayXd> x(out, size());
  x = widths_.array() * (s - centres_.array()).square();
  x -= x.minCoeff();
  x = (x < kNegligible).select((-x).exp(), 0.0);
  x *= s / x.sum();  // the sum is >= 1: the nearest centre contributes exp(0)
}

std::pair<int, int> Basis::shape_and_derivative(double s, double* g, double* dg) const {
  // g_i = s psi_i / S, S = sum psi;  g_i' = psi_i / S + s psi_i' / S - s psi_i S' / S^2.
  const double x0 = smallest_exponent(centres_, widths_, s);
  double sum = 0, dsum = 0;
  int first = size(), last = 0;
  for (int i = 0; i < size(); ++i) {
    const double d = s - centres_[i];
    const double x = widths_[i] * d * d - x0;
    const double p = x < kNegligible ? std::exp(-x) : 0.0;
    if (p > 0) first = std::min(first, i), last = i + 1;
    g[i] = p;
    dg[i] = -2 * widths_[i] * d * p;
    sum += p;
    dsum += dg[i];
  }
  for (int i = 0; i < size(); ++i) {
    const double p = g[i];
    g[i] = s * p / sum;
    dg[i] = p / sum + s * dg[i] / sum - s * p * dsum / (sum * sum);
  }
  return {first, last};
}

}  // namespace mimic
