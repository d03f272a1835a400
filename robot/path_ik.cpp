#include "robot/path_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>

#include "robot/tool_frame.hpp"

#include <limits>

namespace mimic::robot {
namespace {

// Newton stops within these of the pose. Along a path the tolerance shrinks with the samples'
// spacing h: a joint path's accelerations are its second differences, whose noise is about
// 4 x error / h^2, kept under 1e-3 of a Panda's smallest acceleration limit (7.5 rad/s^2).
constexpr double kPositionTolerance = 1e-6;     // m, a single pose
constexpr double kOrientationTolerance = 1e-5;  // rad
struct Tolerance {
  double position = kPositionTolerance, orientation = kOrientationTolerance;
};
Tolerance along_path(double h) {
  const double t = std::clamp(1e-3 * h * h, 1e-11, kPositionTolerance);
  return {t, std::clamp(2 * t, 1e-10, kOrientationTolerance)};
}
constexpr double kMaxStep = 0.2;                // rad per Newton step: the linearization stays honest
// s: along a path the nullspace drifts back toward the start posture with this time constant, as
// the impedance controller's nullspace spring (10 Nm/rad on ~1 kg m^2) pulls it.
constexpr double kPostureTimeConstant = 0.25;
constexpr double kMinManipulability = 1e-4;     // sqrt(det(J J^T)) below this: at a singularity

const JointVector kReady = (JointVector() << 0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398).finished();

struct Pose {
  Eigen::Vector3d p;
  Eigen::Matrix3d r;
};

Vector6 pose_error(const Pose& target, const Eigen::Isometry3d& x) {
  Vector6 e;
  e.head<3>() = target.p - x.translation();
  const Eigen::AngleAxisd a(target.r * x.linear().transpose());
  e.tail<3>() = a.axis() * a.angle();
  return e;
}

// Newton toward `target`, the nullspace pulled toward `posture`: by `posture_gain` of the way in
// the first step only, when given (along a path: a first-order pull, as the controller's
// nullspace spring pulls), else fully at every step until the posture too has converged (a single
// pose: the configuration nearest the posture). Returns the iterations taken, or -1 when it does
// not converge in `max_iterations`.
int solve(const ArmModel& m, ArmData& d, const Pose& target, const JointVector& posture, JointVector& q, int max_iterations,
          double& manipulability, const Tolerance& tol = {}, std::optional<double> posture_gain = std::nullopt) {
  double last_null = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= max_iterations; ++it) {
    const Eigen::Isometry3d& x = forward_kinematics(m, d, q);
    const Vector6 e = pose_error(target, x);
    const Jacobian& j = tool_jacobian(m, d);
    const Eigen::LLT<Matrix6> ldlt(j * j.transpose());  // (J J^T is positive definite off a singularity)
    const bool on_pose = e.head<3>().norm() < tol.position && e.tail<3>().norm() < tol.orientation;
    if (on_pose && it > 0 && (posture_gain || last_null < 10 * tol.orientation)) {
      manipulability = ldlt.info() == Eigen::Success ? ldlt.matrixLLT().diagonal().prod() : 0.0;
      return it;
    }
    if (it == max_iterations) break;
    // The pose's step and the posture's (in the nullspace, at most kMaxStep), each limited on its
    // own: a posture far away must not shrink the step that keeps the tool on the pose.
    JointVector task = j.transpose() * ldlt.solve(e);
    const double largest_task = task.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest_task)) return -1;
    if (largest_task > kMaxStep) task *= kMaxStep / largest_task;
    q += task;
    if (posture_gain && it > 0) continue;
    const JointVector z = (posture_gain ? *posture_gain : 1.0) * (posture - q);
    JointVector null = z - j.transpose() * ldlt.solve(j * z);
    const double largest_null = null.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest_null)) return -1;
    if (largest_null > kMaxStep) null *= kMaxStep / largest_null;
    last_null = largest_null;
    q += null;
  }
  return -1;
}

Pose pose_of(const TrajectorySample& s) { return {s.position, tcp_from_gripper(s.orientation).toRotationMatrix()}; }

}  // namespace

std::optional<IkSolution> start_configuration(const Robot& robot, const Eigen::Isometry3d& tool) {
  const ArmModel& m = robot.model;
  ArmData d;
  const JointVector middle = 0.5 * (m.lower + m.upper);
  JointVector q = kReady;
  double manipulability = 0;
  const Pose target{tool.translation(), tool.linear()};
  if (solve(m, d, target, middle, q, 100, manipulability) >= 0 && joint_limit_margin(m, q) > 0 &&
      manipulability > kMinManipulability) {
    const Eigen::Isometry3d& x = forward_kinematics(m, d, q);
    const Vector6 e = pose_error(target, x);
    return IkSolution{q, e.head<3>().norm(), e.tail<3>().norm(), joint_limit_margin(m, q)};
  }
  return solve_ik_best(m, tool, {kReady});
}

namespace {

double path_margin(const Robot& robot, const JointPath& p) {
  double m = std::numeric_limits<double>::infinity();
  for (const JointVector& q : p.q) m = std::min(m, joint_limit_margin(robot.model, q));
  return m;
}

// The least uniform slowing of the path's joint velocities (1 / lambda) and accelerations
// (1 / lambda^2) to their limits: what PathStart::rate_factor ranks starts by (limit_check then
// measures every limit of the chosen one).
double rate_factor(const Robot& robot, const JointPath& p) {
  if (p.q.size() < 3) return 1;
  std::vector<JointVector> qd, qdd;
  joint_rates(p, qd, qdd);
  double f = 1;
  for (std::size_t k = 0; k < qd.size(); ++k) {
    f = std::max(f, qd[k].cwiseAbs().cwiseQuotient(robot.limits.velocity).maxCoeff());
    f = std::max(f, std::sqrt(qdd[k].cwiseAbs().cwiseQuotient(robot.limits.acceleration).maxCoeff()));
  }
  return f;
}

// The seeds of the start candidates after the first: the ready pose with the wrist and the
// shoulder turned, then a fixed spread of the ranges (the same every run).
std::vector<JointVector> start_seeds(const ArmModel& m) {
  std::vector<JointVector> seeds;
  for (const double q7 : {-2.3, -0.8, 0.8, 2.3})
    for (const double q5 : {0.0, -1.5, 1.5}) {
      JointVector q = kReady;
      q[4] = q5;
      q[6] = q7;
      seeds.push_back(q);
    }
  for (const JointVector& q : spread_seeds(m, 12)) seeds.push_back(q);
  return seeds;
}

}  // namespace

std::size_t check_stride(const Trajectory& trajectory, double spacing) {
  const auto& s = trajectory.samples;
  if (s.size() < 2) return 1;
  return static_cast<std::size_t>(std::max(1.0, std::floor(spacing / (s[1].t - s[0].t) + 1e-9)));
}

std::optional<PathStart> path_start(const Robot& robot, const Trajectory& trajectory, std::size_t stride, double margin) {
  if (trajectory.samples.empty()) return std::nullopt;
  const TrajectorySample& first = trajectory.samples.front();
  const Pose target = pose_of(first);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = target.p;
  tool.linear() = target.r;
  std::optional<PathStart> best;
  // The first start's path within the margin but slow (near a singularity): every candidate is
  // tried and the least slowing wins, so that the choice is the same for the slower rollouts of
  // time scaling and for the simulator, which choose again on what is served.
  bool slow_first = false;
  const auto reach = [](const PathStart& p) { return p.path.unreachable_at ? *p.path.unreachable_at : std::numeric_limits<double>::infinity(); };
  const auto consider = [&](const IkSolution& start) {
    PathStart c{start, joint_path(robot, trajectory, start.q, stride), 0};
    c.margin = path_margin(robot, c.path);
    c.rate_factor = rate_factor(robot, c.path);
    // Reaching further along the path ranks first, then keeping the margin, then the least
    // slowing (up to kSearchPostureAbove alike, unless the search is for the least), then the margin.
    const auto slowing = [&](const PathStart& p) { return slow_first ? p.rate_factor : std::max(p.rate_factor, kSearchPostureAbove); };
    const auto better = [&](const PathStart& a, const PathStart& b) {
      if (reach(a) != reach(b)) return reach(a) > reach(b);
      if ((a.margin >= margin) != (b.margin >= margin)) return a.margin >= margin;
      if (slowing(a) != slowing(b)) return slowing(a) < slowing(b);
      return a.margin > b.margin;
    };
    if (!best || better(c, *best)) best = std::move(c);
    return !best->path.unreachable_at && best->margin >= margin && best->rate_factor <= (slow_first ? 1.0 : kSearchPostureAbove);
  };
  const auto first_choice = start_configuration(robot, tool);
  if (!first_choice) return std::nullopt;
  if (consider(*first_choice)) return best;
  slow_first = !best->path.unreachable_at && best->margin >= margin;
  const ArmModel& m = robot.model;
  ArmData d;
  const JointVector middle = 0.5 * (m.lower + m.upper);
  std::vector<JointVector> tried = {first_choice->q};
  // Each seed's solution nearest the middle of the ranges; then, searching for the least slowing,
  // nearest the seed itself: the redundancy's other elbows and wrists, which the pull toward the
  // middle folds into one. (A path past a joint's range is the gripper symmetry's to cure.)
  for (const bool toward_seed : {false, true}) {
    if (toward_seed && !slow_first) break;
    for (const JointVector& seed : start_seeds(m)) {
      JointVector q = seed;
      double manipulability = 0;
      if (solve(m, d, target, toward_seed ? seed : middle, q, 100, manipulability) < 0 || manipulability < kMinManipulability)
        continue;
      if (joint_limit_margin(m, q) < margin) continue;
      bool seen = false;
      for (const JointVector& t : tried) seen |= (t - q).cwiseAbs().maxCoeff() < 0.1;
      if (seen) continue;
      tried.push_back(q);
      const Eigen::Isometry3d& x = forward_kinematics(m, d, q);
      const Vector6 e = pose_error(target, x);
      if (consider(IkSolution{q, e.head<3>().norm(), e.tail<3>().norm(), joint_limit_margin(m, q)})) return best;
    }
  }
  return best;
}

JointPath joint_path(const Robot& robot, const Trajectory& trajectory, const JointVector& start, std::size_t stride) {
  JointPath path;
  const auto& s = trajectory.samples;
  if (s.empty()) return path;
  if (stride == 0) stride = 1;
  const std::size_t n = (s.size() - 1 + stride - 1) / stride + 1;  // every stride-th and the last
  path.t.reserve(n);
  path.q.reserve(n);
  path.manipulability.reserve(n);
  ArmData d;
  JointVector q = start, previous = start;
  const double h = s.size() > 1 ? (s[1].t - s[0].t) * static_cast<double>(stride) : 1.0;
  const Tolerance tol = along_path(h);
  const double gain = 1 - std::exp(-h / kPostureTimeConstant);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = std::min(k * stride, s.size() - 1);
    // From the last two solutions' straight continuation: a step or two per sample.
    JointVector guess = k >= 2 ? JointVector(2 * q - previous) : q;
    double manipulability = 0;
    int iterations = solve(robot.model, d, pose_of(s[i]), start, guess, 20, manipulability, tol, gain);
    if (iterations < 0 && k >= 2) {  // a poor continuation: from the last solution itself
      guess = q;
      iterations = solve(robot.model, d, pose_of(s[i]), start, guess, 40, manipulability, tol, gain);
    }
    if (iterations < 0 || manipulability < kMinManipulability) {
      path.unreachable_at = s[i].t;
      path.unreachable_reason = iterations < 0 ? "the arm cannot put the tool on this pose from where the path has brought it"
                                               : "the path passes through a singularity of the arm";
      return path;
    }
    previous = q;
    q = guess;
    path.t.push_back(s[i].t);
    path.q.push_back(q);
    path.manipulability.push_back(manipulability);
  }
  return path;
}

void joint_rates(const JointPath& path, std::vector<JointVector>& qd, std::vector<JointVector>& qdd) {
  const std::size_t n = path.q.size();
  qd.assign(n, JointVector::Zero());
  qdd.assign(n, JointVector::Zero());
  if (n < 3) return;
  const auto& q = path.q;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = path.t[k] - path.t[k - 1], h1 = path.t[k + 1] - path.t[k];
    // Three-point differences on a grid whose last step may be shorter.
    qd[k] = (h0 * h0 * (q[k + 1] - q[k]) + h1 * h1 * (q[k] - q[k - 1])) / (h0 * h1 * (h0 + h1));
    qdd[k] = 2 * (h0 * (q[k + 1] - q[k]) - h1 * (q[k] - q[k - 1])) / (h0 * h1 * (h0 + h1));
  }
  // At the ends, second order one-sided (the velocity) and the acceleration's straight continuation.
  qd[0] = (-3 * q[0] + 4 * q[1] - q[2]) / (path.t[2] - path.t[0]);
  qd[n - 1] = (3 * q[n - 1] - 4 * q[n - 2] + q[n - 3]) / (path.t[n - 1] - path.t[n - 3]);
  qdd[0] = n >= 4 ? JointVector(2 * qdd[1] - qdd[2]) : qdd[1];
  qdd[n - 1] = n >= 4 ? JointVector(2 * qdd[n - 2] - qdd[n - 3]) : qdd[n - 2];
}

}  // namespace mimic::robot
