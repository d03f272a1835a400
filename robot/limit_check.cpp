#include "robot/limit_check.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mimic::robot {
namespace {

constexpr const char* kNames[kLimitCount] = {
    "translational_velocity", "translational_acceleration", "translational_jerk", "rotational_velocity",
    "rotational_acceleration", "rotational_jerk", "joint_position", "joint_velocity",
    "joint_acceleration", "joint_jerk", "joint_torque", "joint_torque_rate"};
constexpr const char* kUnits[kLimitCount] = {"m/s", "m/s^2", "m/s^3", "rad/s", "rad/s^2", "rad/s^3",
                                             "rad", "rad/s", "rad/s^2", "rad/s^3", "Nm", "Nm/s"};

// d/dt of a sampled signal at sample k by three-point differences (uneven steps allowed), one-sided
// of second order at the ends (exact for a parabola: a movement from rest has no rate there).
template <class V>
V derivative(const std::vector<double>& t, const std::vector<V>& x, std::size_t k) {
  const std::size_t n = x.size();
  if (n == 2) return (x[1] - x[0]) / (t[1] - t[0]);
  if (k == 0) return (-3 * x[0] + 4 * x[1] - x[2]) / (t[2] - t[0]);
  if (k + 1 == n) return (3 * x[n - 1] - 4 * x[n - 2] + x[n - 3]) / (t[n - 1] - t[n - 3]);
  const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
  return (h0 * h0 * (x[k + 1] - x[k]) + h1 * h1 * (x[k] - x[k - 1])) / (h0 * h1 * (h0 + h1));
}
template <class V>
V second_derivative(const std::vector<double>& t, const std::vector<V>& x, std::size_t k) {
  const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
  return 2 * (h0 * (x[k + 1] - x[k]) - h1 * (x[k] - x[k - 1])) / (h0 * h1 * (h0 + h1));
}

}  // namespace

const char* limit_name(Limit l) { return kNames[static_cast<int>(l)]; }
const char* limit_unit(Limit l) { return kUnits[static_cast<int>(l)]; }
bool is_joint_limit(Limit l) { return static_cast<int>(l) >= kCartesianLimitCount; }

bool Feasibility::within(Limit l) const {
  if (is_joint_limit(l) && !joints_checked) return true;
  const LimitPeak& p = (*this)[l];
  if (l == Limit::joint_position) return p.margin >= joint_position_margin;
  return p.peak <= p.limit;
}

bool Feasibility::within_limits() const {
  for (int i = 0; i < kLimitCount; ++i)
    if (!within(static_cast<Limit>(i))) return false;
  return true;
}

double Feasibility::ratio(Limit l) const {
  if (is_joint_limit(l) && !joints_checked) return 0;
  const LimitPeak& p = (*this)[l];
  if (l == Limit::joint_position) {
    // Not a rate: it does not compete with them until it is too close; then it comes first.
    return within(l) ? 0 : 1e6 + (joint_position_margin - p.margin);
  }
  return p.limit > 0 ? p.peak / p.limit : 0;
}

Limit Feasibility::worst() const {
  Limit w = Limit::translational_velocity;
  for (int i = 1; i < kLimitCount; ++i)
    if (ratio(static_cast<Limit>(i)) > ratio(w)) w = static_cast<Limit>(i);
  return w;
}

void RateProfile::add(Limit l, int power, int joint, double value, double t) {
  Term& slot = terms_[static_cast<std::size_t>(l)][static_cast<std::size_t>(power - 1)][static_cast<std::size_t>(joint + 1)];
  if (value > slot.value) slot = {value, t};
}

double RateProfile::limit_of(Limit l, int joint) const {
  const RobotLimits& L = robot_->limits;
  switch (l) {
    case Limit::translational_velocity: return L.translation.velocity;
    case Limit::translational_acceleration: return L.translation.acceleration;
    case Limit::translational_jerk: return L.translation.jerk;
    case Limit::rotational_velocity: return L.rotation.velocity;
    case Limit::rotational_acceleration: return L.rotation.acceleration;
    case Limit::rotational_jerk: return L.rotation.jerk;
    case Limit::joint_velocity: return L.velocity[joint];
    case Limit::joint_acceleration: return L.acceleration[joint];
    case Limit::joint_jerk: return L.jerk[joint];
    case Limit::joint_torque: return L.torque[joint];
    case Limit::joint_torque_rate: return L.torque_rate[joint];
    case Limit::joint_position: break;
  }
  return 0;
}

RateProfile::RateProfile(const Robot& robot, const Trajectory& trajectory, const JointPath* path, bool from_rest,
                         bool to_rest)
    : robot_(&robot) {
  const auto& s = trajectory.samples;
  const std::size_t n = s.size();
  const double period = robot.limits.control_period;
  if (n == 0) return;
  std::vector<double> t(n);
  std::vector<Vec3> a(n), w(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = s[k].t;
    a[k] = s[k].acceleration;
    w[k] = s[k].angular_velocity;
    add(Limit::translational_velocity, 1, -1, s[k].velocity.norm(), t[k]);
    add(Limit::translational_acceleration, 2, -1, a[k].norm(), t[k]);
    add(Limit::rotational_velocity, 1, -1, w[k].norm(), t[k]);
  }
  // From rest into the first sample and from the last to rest, each within one control period.
  if (from_rest) add(Limit::translational_jerk, 2, -1, a.front().norm() / period, t.front());
  if (to_rest) {
    add(Limit::translational_acceleration, 1, -1, s.back().velocity.norm() / period, t.back());
    add(Limit::translational_jerk, 2, -1, a.back().norm() / period, t.back());
    add(Limit::rotational_acceleration, 1, -1, w.back().norm() / period, t.back());
  }
  if (n >= 2) {
    for (std::size_t k = 0; k < n; ++k) {
      add(Limit::translational_jerk, 3, -1, derivative(t, a, k).norm(), t[k]);
      const Vec3 alpha = derivative(t, w, k);
      add(Limit::rotational_acceleration, 2, -1, alpha.norm(), t[k]);
      if ((k == 0 && from_rest) || (k + 1 == n && to_rest)) add(Limit::rotational_jerk, 2, -1, alpha.norm() / period, t[k]);
      if (k > 0 && k + 1 < n) add(Limit::rotational_jerk, 3, -1, second_derivative(t, w, k).norm(), t[k]);
      if (k > 0) {
        // The mean rate over each step, which no peak within it is below: at a coarse dt the
        // three-point estimates at the samples can miss a sharp peak between them that the
        // samples' own differences show (a robot interpolating them would meet it).
        const double h = t[k] - t[k - 1];
        add(Limit::translational_acceleration, 2, -1, (s[k].velocity - s[k - 1].velocity).norm() / h, t[k]);
        add(Limit::rotational_acceleration, 2, -1, (w[k] - w[k - 1]).norm() / h, t[k]);
      }
    }
  }

  joints_ = path && !path->unreachable_at && path->q.size() >= 3;
  if (!joints_) return;
  const RobotLimits& L = robot.limits;
  const std::size_t m = path->q.size();
  std::vector<JointVector> qd, qdd;
  joint_rates(*path, qd, qdd);
  ArmData d;
  {
    // At the ends, the joint rates from the tool's: the dynamically consistent inverse
    // M^-1 J^T Lambda of its twist and of the twist's rate, the joint motion a Cartesian
    // impedance controller's feed-forward makes (M qdd = J^T Lambda xdd), so a step from or to
    // rest costs the torque it costs there. One-sided differences on a coarse grid would only
    // approach it. (J' qd, second order in a speed that is small there, is left out.)
    const auto from_tool = [&](std::size_t k_path, std::size_t k) {
      const JointVector& q = path->q[k_path];
      forward_kinematics(robot.model, d, q);
      const Jacobian j = tool_jacobian(robot.model, d);
      const Eigen::LDLT<JointMatrix> mass(mass_matrix(robot.model, d, q));
      const Eigen::Matrix<double, kArmDof, 6> minv_jt = mass.solve(j.transpose());
      const Eigen::LDLT<Matrix6> lambda_inverse(j * minv_jt);
      Vector6 twist, rate;
      twist << s[k].velocity, s[k].angular_velocity;
      rate << s[k].acceleration, derivative(t, w, k);
      qd[k_path] = minv_jt * lambda_inverse.solve(twist);
      qdd[k_path] = minv_jt * lambda_inverse.solve(rate);
    };
    // (Only where the robot is at rest beyond the end: elsewhere the path's own rates stand.)
    if (from_rest) from_tool(0, 0);
    if (to_rest) from_tool(m - 1, n - 1);
  }
  t_ = path->t;
  gravity_.resize(m);
  dynamic_.resize(m);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    const JointVector& q = path->q[k];
    for (int i = 0; i < kArmDof; ++i) {
      const double below = q[i] - L.lower[i], above = L.upper[i] - q[i];
      const double distance = std::min(below, above);
      if (distance < nearest) {
        nearest = distance;
        position_ = {q[i], below < above ? L.lower[i] : L.upper[i], t_[k], i, distance};
      }
      add(Limit::joint_velocity, 1, i, std::abs(qd[k][i]), t_[k]);
      add(Limit::joint_acceleration, 2, i, std::abs(qdd[k][i]), t_[k]);
    }
    split_inverse_dynamics(robot.model, d, q, qd[k], qdd[k], gravity_[k], dynamic_[k]);
  }
  gravity_rate_.resize(m);
  dynamic_rate_.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const JointVector jerk = derivative(t_, qdd, k);
    gravity_rate_[k] = derivative(t_, gravity_, k);
    dynamic_rate_[k] = derivative(t_, dynamic_, k);
    for (int i = 0; i < kArmDof; ++i) add(Limit::joint_jerk, 3, i, std::abs(jerk[i]), t_[k]);
  }
  for (int i = 0; i < kArmDof; ++i) {
    // The steps from rest and to rest, as for the tool.
    if (from_rest) {
      add(Limit::joint_jerk, 2, i, std::abs(qdd.front()[i]) / period, t_.front());
      add(Limit::joint_torque_rate, 2, i, std::abs(dynamic_.front()[i]) / period, t_.front());
    }
    if (to_rest) {
      add(Limit::joint_acceleration, 1, i, std::abs(qd.back()[i]) / period, t_.back());
      add(Limit::joint_jerk, 2, i, std::abs(qdd.back()[i]) / period, t_.back());
      add(Limit::joint_torque_rate, 2, i, std::abs(dynamic_.back()[i]) / period, t_.back());
    }
  }
}

Feasibility RateProfile::at(double factor) const {
  Feasibility f;
  f.joints_checked = joints_;
  f.joint_position_margin = robot_->limits.joint_position_margin;
  const auto pick = [&](Limit l, double value, double limit, double t, int joint) {
    LimitPeak& p = f[l];
    if (p.limit == 0 || value / limit > p.peak / p.limit) p = {value, limit, t * factor, joint, limit - value};
  };
  for (int li = 0; li < kLimitCount; ++li) {
    const Limit l = static_cast<Limit>(li);
    if (l == Limit::joint_position) continue;
    if (is_joint_limit(l) && !joints_) continue;
    const int first = is_joint_limit(l) ? 0 : -1;
    f[l] = {0, limit_of(l, first), 0, first, limit_of(l, first)};
    const Slots& slots = terms_[static_cast<std::size_t>(li)];
    for (int power = 1; power <= 3; ++power)
      for (int j = -1; j < kArmDof; ++j) {
        const Term& term = slots[static_cast<std::size_t>(power - 1)][static_cast<std::size_t>(j + 1)];
        if (term.value < 0) continue;
        pick(l, term.value / std::pow(factor, power), limit_of(l, j), term.t, j);
      }
  }
  if (!joints_) return f;
  f[Limit::joint_position] = position_;
  f[Limit::joint_position].t *= factor;
  const double f2 = factor * factor, f3 = f2 * factor;
  for (std::size_t k = 0; k < t_.size(); ++k)
    for (int i = 0; i < kArmDof; ++i) {
      pick(Limit::joint_torque, std::abs(gravity_[k][i] + dynamic_[k][i] / f2), limit_of(Limit::joint_torque, i), t_[k], i);
      pick(Limit::joint_torque_rate, std::abs(gravity_rate_[k][i] / factor + dynamic_rate_[k][i] / f3),
           limit_of(Limit::joint_torque_rate, i), t_[k], i);
    }
  return f;
}

std::optional<TimeScale> RateProfile::least_factor() const {
  const double fraction = robot_->limits.limit_fraction;
  TimeScale scale;
  const auto need = [&](Limit l, double factor) {
    if (factor > scale.factor) {
      scale.factor = factor;
      scale.binding = l;
    }
  };
  for (int li = 0; li < kLimitCount; ++li) {
    const Limit l = static_cast<Limit>(li);
    if (l == Limit::joint_position || (is_joint_limit(l) && !joints_)) continue;
    const Slots& slots = terms_[static_cast<std::size_t>(li)];
    for (int power = 1; power <= 3; ++power)
      for (int j = -1; j < kArmDof; ++j) {
        const Term& term = slots[static_cast<std::size_t>(power - 1)][static_cast<std::size_t>(j + 1)];
        if (term.value > 0) need(l, std::pow(term.value / (fraction * limit_of(l, j)), 1.0 / power));
      }
  }
  if (!joints_) return scale;
  for (std::size_t k = 0; k < t_.size(); ++k)
    for (int i = 0; i < kArmDof; ++i) {
      // |G + D / f^2| <= tau: G + D / f^2 moves monotonically from G + D (f = 1) to G.
      const double tau = fraction * limit_of(Limit::joint_torque, i), g = gravity_[k][i], dyn = dynamic_[k][i];
      if (std::abs(g) >= tau) return std::nullopt;
      if (std::abs(g + dyn) > tau) need(Limit::joint_torque, std::sqrt(dyn > 0 ? dyn / (tau - g) : -dyn / (tau + g)));
      // |G' / f + D' / f^3| <= rate, through the bound |G'| mu + |D'| mu^3 <= rate (mu = 1 / f),
      // which rises with mu: its root by bisection.
      const double rate = fraction * limit_of(Limit::joint_torque_rate, i);
      const double a = std::abs(gravity_rate_[k][i]), b = std::abs(dynamic_rate_[k][i]);
      if (a + b > rate) {
        double lo = 0, hi = 1;
        for (int it = 0; it < 60; ++it) {
          const double mu = 0.5 * (lo + hi);
          (a * mu + b * mu * mu * mu > rate ? hi : lo) = mu;
        }
        need(Limit::joint_torque_rate, 1 / lo);
      }
    }
  return scale;
}

std::string describe_peak(const RobotLimits& limits, Limit l, const LimitPeak& p) {
  char buf[256];
  const std::string joint = p.joint >= 0 ? " of " + limits.joint_names[static_cast<std::size_t>(p.joint)] : "";
  if (l == Limit::joint_position) {
    std::snprintf(buf, sizeof buf, "joint_position%s reaches %.4g rad at t = %.3f s, %.3g rad %s its limit %.4g rad (the path keeps %.3g rad inside)",
                  joint.c_str(), p.peak, p.t, std::abs(p.margin), p.margin >= 0 ? "inside" : "beyond", p.limit,
                  limits.joint_position_margin);
  } else {
    std::snprintf(buf, sizeof buf, "%s%s peaks at %.4g %s at t = %.3f s (limit %.4g %s)", limit_name(l), joint.c_str(), p.peak,
                  limit_unit(l), p.t, p.limit, limit_unit(l));
  }
  return buf;
}

}  // namespace mimic::robot
