#include "learn/dmp/fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/dmp/basis.hpp"
#include "learn/dmp/euler_angles.hpp"
#include "learn/dmp/step_map.hpp"
#include "learn/dmp/finite_difference.hpp"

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
  MatrixXd psi;    // N x B, raw activations (LWR only)
  MatrixXd shape;  // N x B, s * psi / sum psi
  VectorXd s;      // N
};

Design make_design(const Basis& basis, const std::vector<double>& u, bool raw_activations) {
  const auto n = static_cast<Eigen::Index>(u.size());
  Design d{MatrixXd(raw_activations ? n : 0, basis.size()), MatrixXd(n, basis.size()), VectorXd(n)};
  Eigen::RowVectorXd row(basis.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = basis.phase(u[static_cast<std::size_t>(i)]);
    d.s[i] = s;
    basis.shape(s, row.data());
    d.shape.row(i) = row;
    if (raw_activations) {
      basis.activations(s, row.data());
      d.psi.row(i) = row;
    }
  }
  return d;
}

// gram^-1 rhs for the regressions' symmetric, positive semi-definite normal equations (lower
// triangle filled): Cholesky, which needs no pivoting once the ridge makes gram definite, and
// LDLT only when it does not (ridge_lambda 0 on a rank-deficient design).
MatrixXd solve_normal_equations(const MatrixXd& gram, const MatrixXd& rhs) {
  const Eigen::LLT<MatrixXd, Eigen::Lower> llt(gram);
  if (llt.info() == Eigen::Success) return llt.solve(rhs);
  return gram.selfadjointView<Eigen::Lower>().ldlt().solve(rhs);
}

// Weights W (B x channels) so that shape * W * diag(scale) ~ targets (N x channels).
// Ridge: one factorization of (shape^T shape + lambda I) serves every channel; the penalty is on
// the forcing in the target's units (scale * w), so the original form's per-axis (g - x0) does
// not change how strongly an axis is regularized.
MatrixXd regress(const Design& d, const VectorXd& scale, const MatrixXd& targets,
                 const LearnParams& p) {
  const Eigen::Index b = d.shape.cols(), channels = targets.cols();
  MatrixXd w(b, channels);
  if (p.regression == Regression::lwr) {
    // The paper's LWR: w_i = (xi^T Gamma_i F) / (xi^T Gamma_i xi), xi = s * scale.
    for (Eigen::Index c = 0; c < channels; ++c) {
      const VectorXd xi = d.s * scale[c];
      for (Eigen::Index i = 0; i < b; ++i) {
        const double num_i = (d.psi.col(i).array() * xi.array() * targets.col(c).array()).sum();
        const double den_i = (d.psi.col(i).array() * xi.array().square()).sum();
        w(i, c) = den_i > 1e-300 ? num_i / den_i : 0;
      }
    }
    return w;
  }
  MatrixXd gram = MatrixXd::Zero(b, b);
  gram.selfadjointView<Eigen::Lower>().rankUpdate(d.shape.transpose());
  gram.diagonal().array() += p.ridge_lambda;
  w = solve_normal_equations(gram, d.shape.transpose() * targets);
  for (Eigen::Index c = 0; c < channels; ++c) w.col(c) /= scale[c];
  return w;
}

// The positions the rollout reaches at the fit rows' phase times, as an affine function of the
// weights: x_a(row) = free(row, a) + scale_a * (basis * w_a)(row): each basis function's forcing
// from rest, and the weightless system (spring to g; for the modified form also its
// -K (g - x0) s term) from x0. Both integrators at the rollout's step approximate the exact
// system, so the fit models that: RK4 (learn/dmp/step_map.hpp) in steps of at most
// kMaxFitStep tau between the rows (one step per sample at 30 Hz for a 2 s demo; more across a
// gap in an irregular recording, where one long step would be inexact or unstable).
constexpr double kMaxFitStep = 0.02;
struct LinearResponse {
  MatrixXd basis;  // rows x B
  MatrixXd free;   // rows x 3
};

// A linear DMP's terms for linear_response: stiffness, damping, start and goal, and whether it is
// the modified form (the position in that formulation, or the Euler angles).
struct LinearDmp {
  double K, D;
  Vec3 start, goal;
  bool modified;
};

LinearResponse linear_response(const Basis& basis, const Design& d, const std::vector<double>& u, double tau,
                                   const LinearDmp& dmp) {
  const Eigen::Index rows = d.shape.rows(), b = d.shape.cols();
  const double K = dmp.K, D = dmp.D;
  const bool modified = dmp.modified;
  const double basis_gain = modified ? K : 1.0;
  LinearResponse out{MatrixXd::Zero(rows, b), MatrixXd(rows, 3)};
  // Every vector the loop needs, allocated once (this loop is most of a fit's time).
  Eigen::RowVectorXd x = Eigen::RowVectorXd::Zero(b), v = Eigen::RowVectorXd::Zero(b), x_next(b), mid(b), start(b), end(b);
  Eigen::RowVector3d xf = dmp.start.transpose(), vf = Eigen::RowVector3d::Zero();
  const Eigen::RowVector3d g = dmp.goal.transpose(), span = (dmp.goal - dmp.start).transpose();
  // The weightless drive; only the modified form's depends on the phase.
  auto free_drive = [&](double u_at) -> Eigen::RowVector3d {
    return modified ? Eigen::RowVector3d(K * g - basis.phase(u_at) * K * span) : Eigen::RowVector3d(K * g);
  };
  out.free.row(0) = xf;
  for (Eigen::Index r = 0; r + 1 < rows; ++r) {
    const auto k = static_cast<std::size_t>(r);
    const double du_row = u[k + 1] - u[k];
    const int steps = std::max(1, static_cast<int>(std::ceil(du_row / kMaxFitStep - 1e-9)));
    const double du = du_row / steps;
    const StepMap m = step_map(K, D, tau, du * tau, true);
    start = d.shape.row(r);
    for (int j = 0; j < steps; ++j) {
      const double ua = u[k] + j * du, ub = j + 1 == steps ? u[k + 1] : ua + du;
      basis.shape(basis.phase(ua + 0.5 * du), mid.data());
      if (j + 1 == steps) end = d.shape.row(r + 1);
      else basis.shape(basis.phase(ub), end.data());
      // The basis drive is basis_gain * shape: the gain goes into the step's coefficients.
      x_next.noalias() = m.p_xx * x + m.p_xv * v + (basis_gain * m.g0_x) * start + (basis_gain * m.gm_x) * mid +
                         (basis_gain * m.g1_x) * end;
      v = m.p_vx * x + m.p_vv * v + (basis_gain * m.g0_v) * start + (basis_gain * m.gm_v) * mid +
          (basis_gain * m.g1_v) * end;
      x.swap(x_next);
      const Eigen::RowVector3d f0 = free_drive(ua), fm = free_drive(ua + 0.5 * du), f1 = free_drive(ub);
      const Eigen::RowVector3d xf_next = m.p_xx * xf + m.p_xv * vf + m.g0_x * f0 + m.gm_x * fm + m.g1_x * f1;
      vf = m.p_vx * xf + m.p_vv * vf + m.g0_v * f0 + m.gm_v * fm + m.g1_v * f1;
      xf = xf_next;
      start.swap(end);
    }
    out.basis.row(r + 1) = x;
    out.free.row(r + 1) = xf;
  }
  return out;
}

// Weights (B x 3) whose rollout best matches `positions` (rows x 3) in least squares, with a
// ridge penalty relative to the design's own scale (the responses are millimetres per unit of
// forcing, so an absolute lambda would mean nothing).
MatrixXd regress_to_samples(const LinearResponse& r, const MatrixXd& positions, const VectorXd& scale,
                           const LearnParams& p) {
  const Eigen::Index b = r.basis.cols();
  MatrixXd gram = MatrixXd::Zero(b, b);
  gram.selfadjointView<Eigen::Lower>().rankUpdate(r.basis.transpose());
  const double level = gram.diagonal().mean();
  gram.diagonal().array() += p.ridge_lambda * level;
  MatrixXd w = solve_normal_equations(gram, r.basis.transpose() * (positions - r.free));
  for (Eigen::Index c = 0; c < 3; ++c) w.col(c) /= scale[c];
  return w;
}

// The forcing target of one axis at one sample from its value x, velocity v and acceleration a.
double forcing_target(bool modified, double K, double D, double tau, double x, double v, double a, double x0,
                      double g, double s) {
  return modified ? (tau * tau * a + D * tau * v) / K - (g - x) + (g - x0) * s
                  : tau * tau * a - K * (g - x) + D * tau * v;
}

// Samples (rows x 3): the demo's n values, then the goal held for the rest rows.
MatrixXd samples_then_rest(const std::vector<Vec3>& values, Eigen::Index rows) {
  MatrixXd out(rows, 3);
  const auto n = static_cast<Eigen::Index>(values.size());
  for (Eigen::Index i = 0; i < n; ++i) out.row(i) = values[static_cast<std::size_t>(i)].transpose();
  for (Eigen::Index r = n; r < rows; ++r) out.row(r) = values.back().transpose();
  return out;
}

// Forcing targets (rows x 3) of a linear DMP through `values` (the demo's n samples, at rest at
// the goal after them).
MatrixXd forcing_targets(const std::vector<Vec3>& values, const Differentiator& diff, const Design& design,
                         Eigen::Index rows, double tau, const LinearDmp& dmp) {
  MatrixXd targets(rows, 3);
  const std::size_t n = values.size();
  for (int a = 0; a < 3; ++a) {
    const double x0 = dmp.start[a], g = dmp.goal[a];
    auto x = [&](std::size_t j) { return values[j][a]; };
    for (std::size_t i = 0; i < n; ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      targets(r, a) = forcing_target(dmp.modified, dmp.K, dmp.D, tau, x(i), diff.at(i, 1, x), diff.at(i, 2, x), x0,
                                     g, design.s[r]);
    }
    for (Eigen::Index r = static_cast<Eigen::Index>(n); r < rows; ++r)  // at rest at the goal
      targets(r, a) = forcing_target(dmp.modified, dmp.K, dmp.D, tau, g, 0, 0, x0, g, design.s[r]);
  }
  return targets;
}

}  // namespace

void validate_demonstration(const Demonstration& demo) {
  const std::size_t n = demo.t.size();
  if (demo.position.size() != n || demo.orientation.size() != n || demo.grip.size() != n)
    throw InputError("demo", "time, position, orientation and grip columns differ in length");
  if (n < 5) throw InputError("demo", "has " + std::to_string(n) + " samples; at least 5 are needed");
  for (std::size_t i = 0; i < n; ++i) {
    const auto at = [&] { return " at sample " + std::to_string(i) + " (t=" + num(demo.t[i]) + ")"; };
    if (!std::isfinite(demo.t[i])) throw InputError("demo.t", "is not finite" + at());
    if (i > 0 && !(demo.t[i] > demo.t[i - 1]))
      throw InputError("demo.t", "time must increase strictly" + at());
    if (!demo.position[i].allFinite()) throw InputError("demo.position", "is not finite" + at());
    if (!demo.orientation[i].coeffs().allFinite() ||
        std::abs(demo.orientation[i].norm() - 1) > 1e-6)
      throw InputError("demo.orientation", "is not a unit quaternion" + at());
    if (!std::isfinite(demo.grip[i])) throw InputError("demo.grip", "is not finite" + at());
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
  // The regression also sees the demonstration at rest at its goal for a fifth of tau after it
  // ends (x = g, v = a = 0). A DMP is meant to arrive and stay; without these samples the last
  // basis weight, which alone shapes the forcing after tau, is set by the noisiest derivatives of
  // the recording (its last few samples, where s is smallest), and a new goal then sees a slowly
  // decaying push of centimetres after tau.
  const std::size_t rest = std::max<std::size_t>(3, (n - 1) / 5);
  std::vector<double> u_fit = u;
  for (std::size_t j = 1; j <= rest; ++j) u_fit.push_back(1.0 + static_cast<double>(j) / static_cast<double>(n - 1));
  const Design design = make_design(basis, u_fit, params.regression == Regression::lwr);
  const bool in_position = params.regression == Regression::position;
  const Differentiator diff(t);
  const auto rows = static_cast<Eigen::Index>(n + rest);

  // Position.
  skill.start = demo.position.front();
  skill.goal = demo.position.back();
  for (const Vec3& p : demo.position) skill.extent = std::max(skill.extent, (p - skill.start).norm());
  VectorXd scale = VectorXd::Ones(3);
  const LinearDmp position{K, D, skill.start, skill.goal, params.formulation == Formulation::modified};
  if (params.formulation == Formulation::original) {
    for (int a = 0; a < 3; ++a) {
      const double span = skill.goal[a] - skill.start[a];
      if (std::abs(span) < 1e-4) {
        const char* axis = a == 0 ? "x" : a == 1 ? "y" : "z";
        throw InputError("formulation",
                         std::string("the original form scales each axis by goal - start, and the "
                                     "demo's ") +
                             axis + " axis ends " + num(std::abs(span) * 1000) +
                             " mm from where it starts: use formulation=scaled (the default) or modified");
      }
      scale[a] = span;
    }
  }
  // Euler angles (orientation=euler): the paper's modified DMP on the hand's yaw, pitch, roll.
  const bool euler = params.orientation == OrientationMode::euler;
  const std::vector<Vec3> angles = euler ? hand_euler_path(demo.orientation) : std::vector<Vec3>{};
  if (euler) {
    skill.euler_start = angles.front();
    skill.euler_goal = angles.back();
  }
  const LinearDmp euler_dmp{K, D, skill.euler_start, skill.euler_goal, true};

  // Orientation: the profile to replay and a quaternion DMP.
  std::vector<Quat> q = demo.orientation;
  make_hemisphere_continuous(q);
  skill.profile_u = u;
  skill.profile = q;
  skill.start_orientation = q.front();
  skill.goal_orientation = q.back();
  const std::vector<Vec3> w = angular_velocities(diff, q);
  MatrixXd rot_targets = MatrixXd::Zero(rows, 3);  // at rest at the goal: zero after the demo
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 e = rotation_between(q[i], skill.goal_orientation);
    for (int a = 0; a < 3; ++a) {
      const double dw = diff.at(i, 1, [&](std::size_t j) { return w[j][a]; });
      rot_targets(static_cast<Eigen::Index>(i), a) = tau * tau * dw - K * e[a] + D * tau * w[i][a];
    }
  }

  if (in_position) {
    // Position (and Euler angles) by the rollout; the quaternion DMP (not linear) by its forcing.
    const MatrixXd positions = samples_then_rest(demo.position, rows);
    const LinearResponse response = linear_response(basis, design, u_fit, tau, position);
    skill.position_weights = regress_to_samples(response, positions, scale, params).transpose();
    if (euler) {
      const LinearResponse angle_response = linear_response(basis, design, u_fit, tau, euler_dmp);
      skill.euler_weights =
          regress_to_samples(angle_response, samples_then_rest(angles, rows), VectorXd::Ones(3), params).transpose();
    }
    LearnParams ridge = params;
    ridge.regression = Regression::ridge;
    skill.orientation_weights = regress(design, VectorXd::Ones(3), rot_targets, ridge).transpose();
  } else {
    const Eigen::Index channels = euler ? 9 : 6;
    MatrixXd all_targets(rows, channels);
    VectorXd all_scale = VectorXd::Ones(channels);
    all_targets.leftCols(3) = forcing_targets(demo.position, diff, design, rows, tau, position);
    all_targets.middleCols(3, 3) = rot_targets;
    if (euler) all_targets.rightCols(3) = forcing_targets(angles, diff, design, rows, tau, euler_dmp);
    all_scale.head(3) = scale;
    const MatrixXd weights = regress(design, all_scale, all_targets, params);
    skill.position_weights = weights.leftCols(3).transpose();
    skill.orientation_weights = weights.middleCols(3, 3).transpose();
    if (euler) skill.euler_weights = weights.rightCols(3).transpose();
  }

  // Gripper schedule: a change between two samples happens halfway between them.
  auto closed = [&](std::size_t i) { return demo.grip[i] >= 0.5 ? 1.0 : 0.0; };
  skill.grip_initial = closed(0);
  for (std::size_t i = 1; i < n; ++i)
    if (closed(i) != closed(i - 1)) skill.grip_events.push_back({0.5 * (u[i - 1] + u[i]), closed(i)});
  return skill;
}

}  // namespace mimic
