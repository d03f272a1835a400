#pragma once
// Helpers of the ProMP tests: the true mean of a synthesized set and the learned mean's path.
#include <vector>

#include "learn/dmp/rollout.hpp"
#include "learn/promp/promp.hpp"
#include "learn/synth/varied_task.hpp"

namespace mimic::testing {

// The mean skill rolled out at 1 ms (default request: the demonstrations' own frame).
inline Trajectory mean_rollout(const Skill& skill) {
  const SkillModel model(skill);
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  return rollout(model, r);
}

inline Vec3 position_at(const Trajectory& traj, double t) {
  const double x = t / (traj.samples[1].t - traj.samples[0].t);
  const auto k = std::min(static_cast<std::size_t>(std::max(x, 0.0)), traj.size() - 2);
  const double f = std::clamp(x - static_cast<double>(k), 0.0, 1.0);
  return (1 - f) * traj.samples[k].position + f * traj.samples[k + 1].position;
}

// The true mean path of demonstrations `which` of `task`, at phase u: the mean position, at the mean
// of the times they reach u.
struct TruePoint {
  double t;
  Vec3 mean;
  Vec3 std;  // per axis, sample standard deviation
};
inline std::vector<TruePoint> true_mean_path(const synth::VariedTask& task, const std::vector<std::size_t>& which,
                                             int points = 200) {
  std::vector<TruePoint> out;
  const auto n = static_cast<double>(which.size());
  for (int k = 0; k <= points; ++k) {
    const double u = static_cast<double>(k) / points;
    TruePoint p{0, Vec3::Zero(), Vec3::Zero()};
    for (std::size_t i : which) {
      p.t += task.time_at(i, u) / n;
      p.mean += task.position(i, u) / n;
    }
    for (std::size_t i : which) p.std += (task.position(i, u) - p.mean).array().square().matrix() / (n - 1);
    p.std = p.std.cwiseSqrt();
    out.push_back(p);
  }
  return out;
}

inline double rms_to_true_mean(const Skill& mean, const std::vector<TruePoint>& truth) {
  const Trajectory traj = mean_rollout(mean);
  double sum = 0;
  for (const TruePoint& p : truth) sum += (position_at(traj, p.t) - p.mean).squaredNorm();
  return std::sqrt(sum / static_cast<double>(truth.size()));
}

}  // namespace mimic::testing
