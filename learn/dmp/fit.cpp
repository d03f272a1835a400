#include "learn/dmp/fit.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "learn/dmp/basis.hpp"
#include "learn/finite_difference.hpp"

namespace mimic {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Design {
  MatrixXd psi;    // N x B, raw activations (LWR)
  MatrixXd shape;  // N x B, s * psi / sum psi (ridge)
  VectorXd s;      // N
};

Design make_design(const Basis& basis, const std::vector<double>& u) {
  const auto n = static_cast<Eigen::Index>(u.size());
  Design d{MatrixXd(n, basis.size()), MatrixXd(n, basis.size()), VectorXd(n)};
  Eigen::RowVectorXd row(basis.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = basis.phase(u[static_cast<std::size_t>(i)]);
    d.s[i] = s;
    basis.activations(s, row.data());
    d.psi.row(i) = row;
    const double sum = row.sum();
    d.shape.row(i) = sum > 1e-300 ? Eigen::RowVectorXd(row * (s / sum)) : Eigen::RowVectorXd::Zero(basis.size());
  }
  return d;
}

// Weights w so that scale * shape * w ~ target.
VectorXd regress(const Design& d, double scale, const VectorXd& target, const LearnParams& p) {
  const Eigen::Index b = d.shape.cols();
  if (p.regression == Regression::lwr) {
    // The paper's LWR: w_i = (xi^T Gamma_i F) / (xi^T Gamma_i xi), xi = s * scale.
    VectorXd w(b);
    const VectorXd xi = d.s * scale;
    for (Eigen::Index i = 0; i < b; ++i) {
      const double num_i = (d.psi.col(i).array() * xi.array() * target.array()).sum();
      const double den_i = (d.psi.col(i).array() * xi.array().square()).sum();
      w[i] = den_i > 1e-300 ? num_i / den_i : 0;
    }
    return w;
  }
  const MatrixXd a = scale * d.shape;
  MatrixXd gram = a.transpose() * a;
  gram.diagonal().array() += p.ridge_lambda;
  return gram.ldlt().solve(a.transpose() * target);
}

}  // namespace

void validate_demonstration(const Demonstration& demo) {
  const std::size_t n = demo.t.size();
  if (demo.position.size() != n || demo.orientation.size() != n || demo.grip.size() != n)
    throw InputError("demo", "time, position, orientation and grip columns differ in length");
  if (n < 5) throw InputError("demo", "has " + std::to_string(n) + " samples; at least 5 are needed");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = " at sample " + std::to_string(i) + " (t=" + num(demo.t[i]) + ")";
    if (!std::isfinite(demo.t[i])) throw InputError("demo.t", "is not finite" + at);
    if (i > 0 && !(demo.t[i] > demo.t[i - 1]))
      throw InputError("demo.t", "time must increase strictly" + at);
    if (!demo.position[i].allFinite()) throw InputError("demo.position", "is not finite" + at);
    if (!demo.orientation[i].coeffs().allFinite() ||
        std::abs(demo.orientation[i].norm() - 1) > 1e-6)
      throw InputError("demo.orientation", "is not a unit quaternion" + at);
    if (!std::isfinite(demo.grip[i])) throw InputError("demo.grip", "is not finite" + at);
  }
}

Skill fit_skill(const Demonstration& demo, const LearnParams& params) {
  params.validate();
  validate_demonstration(demo);
  const std::size_t n = demo.size();
  if (n < static_cast<std::size_t>(params.bases))
    throw InputError("bases", "the demo has " + std::to_string(n) + " samples, fewer than the " +
                                  std::to_string(params.bases) +
                                  " basis functions asked for: lower bases or record longer");

  Skill skill;
  skill.params = params;
  skill.params.damping = params.damping_or_default();
  const double K = params.stiffness, D = *skill.params.damping;
  const double tau = demo.t.back() - demo.t.front();
  skill.tau = tau;
  skill.demo_samples = n;

  std::vector<double> t(n), u(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = demo.t[i] - demo.t.front();
    u[i] = t[i] / tau;
  }
  const Basis basis(params.bases, params.alpha_s);
  const Design design = make_design(basis, u);
  const Differentiator diff(t);

  // Position.
  skill.start = demo.position.front();
  skill.goal = demo.position.back();
  skill.position_weights.resize(3, params.bases);
  for (int a = 0; a < 3; ++a) {
    const double x0 = skill.start[a], g = skill.goal[a];
    if (params.formulation == Formulation::original && std::abs(g - x0) < 1e-4) {
      const char* axis = a == 0 ? "x" : a == 1 ? "y" : "z";
      throw InputError("formulation",
                       std::string("the original form scales each axis by goal - start, and the "
                                   "demo's ") +
                           axis + " axis ends " + num(std::abs(g - x0) * 1000) +
                           " mm from where it starts: use formulation=modified");
    }
    VectorXd target(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      auto x = [&](std::size_t j) { return demo.position[j][a]; };
      const double xi = x(i), v = diff.at(i, 1, x), acc = diff.at(i, 2, x);
      target[static_cast<Eigen::Index>(i)] =
          params.formulation == Formulation::original
              ? tau * tau * acc - K * (g - xi) + D * tau * v
              : (tau * tau * acc + D * tau * v) / K - (g - xi) + (g - x0) * design.s[static_cast<Eigen::Index>(i)];
    }
    const double scale = params.formulation == Formulation::original ? g - x0 : 1.0;
    skill.position_weights.row(a) = regress(design, scale, target, params).transpose();
  }

  // Orientation: the profile to replay and a quaternion DMP.
  std::vector<Quat> q = demo.orientation;
  make_hemisphere_continuous(q);
  skill.profile_u = u;
  skill.profile = q;
  skill.start_orientation = q.front();
  skill.goal_orientation = q.back();
  std::vector<Vec3> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    Quat dq;
    for (int c = 0; c < 4; ++c)
      dq.coeffs()[c] = diff.at(i, 1, [&](std::size_t j) { return q[j].coeffs()[c]; });
    w[i] = 2 * (dq * q[i].conjugate()).vec();
  }
  skill.orientation_weights.resize(3, params.bases);
  for (int a = 0; a < 3; ++a) {
    VectorXd target(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const double dw = diff.at(i, 1, [&](std::size_t j) { return w[j][a]; });
      const double e = rotation_between(q[i], skill.goal_orientation)[a];
      target[static_cast<Eigen::Index>(i)] = tau * tau * dw - K * e + D * tau * w[i][a];
    }
    skill.orientation_weights.row(a) = regress(design, 1.0, target, params).transpose();
  }

  // Gripper schedule: a change between two samples happens halfway between them.
  auto closed = [&](std::size_t i) { return demo.grip[i] >= 0.5 ? 1.0 : 0.0; };
  skill.grip_initial = closed(0);
  for (std::size_t i = 1; i < n; ++i)
    if (closed(i) != closed(i - 1)) skill.grip_events.push_back({0.5 * (u[i - 1] + u[i]), closed(i)});
  return skill;
}

}  // namespace mimic
