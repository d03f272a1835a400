#include "learn/dmp/learn_skill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/rotation.hpp"
#include "learn/dmp/fit.hpp"
#include "learn/dmp/rollout.hpp"

namespace mimic {

SkillQuality measure_reproduction(const Skill& skill, const Demonstration& demo) {
  const SkillModel model(skill);
  RolloutRequest req;
  req.dt = 1e-3;
  req.continue_past_tau = false;
  const Trajectory traj = rollout(model, req);
  SkillQuality q;
  double sum = 0, sum_rot = 0;
  const double t0 = demo.t.front();
  for (std::size_t i = 0; i < demo.size(); ++i) {
    const double t = demo.t[i] - t0;
    const double x = t / req.dt;
    const auto k = std::min(static_cast<std::size_t>(x), traj.size() - 2);
    const double f = std::clamp(x - static_cast<double>(k), 0.0, 1.0);
    const Vec3 p = (1 - f) * traj.samples[k].position + f * traj.samples[k + 1].position;
    const double e = (p - demo.position[i]).norm();
    sum += e * e;
    q.reproduction_max = std::max(q.reproduction_max, e);
    if (skill.params.orientation != OrientationMode::replay) {
      const Quat r = slerp(traj.samples[k].orientation, traj.samples[k + 1].orientation, f);
      const double a = angular_distance(r, demo.orientation[i]) * 180 / std::numbers::pi;
      sum_rot += a * a;
    }
  }
  q.reproduction_rmse = std::sqrt(sum / static_cast<double>(demo.size()));
  q.orientation_rmse_deg = std::sqrt(sum_rot / static_cast<double>(demo.size()));
  return q;
}

Skill learn_skill(const Demonstration& demo, const LearnParams& params) {
  Skill skill = fit_skill(demo, params);
  skill.quality = measure_reproduction(skill, demo);
  return skill;
}

}  // namespace mimic
