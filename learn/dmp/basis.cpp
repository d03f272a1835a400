#include "learn/dmp/basis.hpp"

#include <cmath>
#include <numbers>

namespace mimic {

Basis::Basis(int count, double alpha_s) : alpha_s_(alpha_s), centres_(count), widths_(count) {
  for (int i = 0; i < count; ++i)
    centres_[i] = std::exp(-alpha_s * static_cast<double>(i) / (count - 1));
  // Neighbours cross at half height: exp(-h (d / 2)^2) = 1/2  =>  h = 4 ln 2 / d^2.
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

void Basis::shape(double s, double* out) const {
  activations(s, out);
  double sum = 0;
  for (int i = 0; i < size(); ++i) sum += out[i];
  const double scale = sum > 1e-300 ? s / sum : 0;
  for (int i = 0; i < size(); ++i) out[i] *= scale;
}

void Basis::shape_and_derivative(double s, double* g, double* dg) const {
  // g_i = s psi_i / S, S = sum psi;  g_i' = psi_i / S + s psi_i' / S - s psi_i S' / S^2.
  double sum = 0, dsum = 0;
  for (int i = 0; i < size(); ++i) {
    const double d = s - centres_[i];
    const double p = std::exp(-widths_[i] * d * d);
    g[i] = p;
    dg[i] = -2 * widths_[i] * d * p;
    sum += p;
    dsum += dg[i];
  }
  if (sum <= 1e-300) {
    for (int i = 0; i < size(); ++i) g[i] = dg[i] = 0;
    return;
  }
  for (int i = 0; i < size(); ++i) {
    const double p = g[i];
    g[i] = s * p / sum;
    dg[i] = p / sum + s * dg[i] / sum - s * p * dsum / (sum * sum);
  }
}

}  // namespace mimic
