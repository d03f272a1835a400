#include "learn/promp/response_table.hpp"

#include <algorithm>
#include <cmath>

#include "learn/dmp/basis.hpp"

namespace mimic {

ResponseTable::ResponseTable(int bases, double alpha_s, double K, double D) : bases_(bases) {
  const Basis basis(bases, alpha_s);
  const auto nodes = static_cast<Eigen::Index>(std::lround(kSpan / kStep)) + 1;
  const Eigen::Index channels = bases + 1;  // c, then phi_i
  values_.resize(nodes, bases + 2);
  // State (x, v) per channel; the drive of channel 0 is K * 1 (unit goal), of channel i its shape.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(channels), v = Eigen::VectorXd::Zero(channels);
  Eigen::VectorXd drive_row(channels);
  auto drive = [&](double u) -> const Eigen::VectorXd& {
    drive_row[0] = K;
    basis.shape(basis.phase(u), drive_row.data() + 1);
    return drive_row;
  };
  auto store = [&](Eigen::Index k) {
    values_(k, 0) = 1 - x[0];
    values_(k, 1) = x[0];
    values_.row(k).tail(bases) = x.tail(bases).transpose();
  };
  store(0);
  const double h = kStep;
  for (Eigen::Index k = 1; k < nodes; ++k) {
    const double u = static_cast<double>(k - 1) * h;
    const Eigen::VectorXd f0 = drive(u), fm = drive(u + h / 2), f1 = drive(u + h);
    // x' = v, v' = f - K x - D v, with f the channel's drive.
    const Eigen::VectorXd k1x = v, k1v = f0 - K * x - D * v;
    const Eigen::VectorXd x2 = x + h / 2 * k1x, v2 = v + h / 2 * k1v;
    const Eigen::VectorXd k2x = v2, k2v = fm - K * x2 - D * v2;
    const Eigen::VectorXd x3 = x + h / 2 * k2x, v3 = v + h / 2 * k2v;
    const Eigen::VectorXd k3x = v3, k3v = fm - K * x3 - D * v3;
    const Eigen::VectorXd x4 = x + h * k3x, v4 = v + h * k3v;
    const Eigen::VectorXd k4x = v4, k4v = f1 - K * x4 - D * v4;
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    store(k);
  }
}

Eigen::RowVectorXd ResponseTable::row(double u) const {
  const double x = std::clamp(u, 0.0, kSpan) / kStep;
  const auto last = values_.rows() - 1;
  const auto k = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), last - 1);
  const double f = std::clamp(x - static_cast<double>(k), 0.0, 1.0);
  return (1 - f) * values_.row(k) + f * values_.row(k + 1);
}

}  // namespace mimic
