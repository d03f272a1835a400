#include "learn/promp/promp.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/dmp/fit.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/spatial_scaling.hpp"
#include "learn/promp/outliers.hpp"
#include "learn/promp/response_table.hpp"
#include "learn/promp/served_spread.hpp"

namespace mimic {
namespace {

// The mean-frame position of parameters theta at phase u (learn/promp/response_table.hpp).
Vec3 position_at(const ResponseTable& table, const Eigen::VectorXd& theta, double u) {
  const Eigen::RowVectorXd j = table.row(u);
  const int b = table.bases();
  Vec3 x;
  for (int a = 0; a < 3; ++a)
    x[a] = j[0] * theta[a] + j[1] * theta[3 + a] + j.tail(b).dot(theta.segment(6 + a * b, b));
  return x;
}

double minimum_jerk(double u) {
  if (u >= 1) return 1;
  if (u <= 0) return 0;
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

// The chordal mean of unit quaternions (the eigenvector of sum q q^T), refined by Karcher steps:
// the rotation closest to all of them.
Quat mean_orientation(const std::vector<Quat>& qs) {
  Quat m = qs.front();
  for (int iteration = 0; iteration < 3; ++iteration) {
    Vec3 sum = Vec3::Zero();
    for (const Quat& q : qs) sum += rotation_between(m, q);
    m = (quat_exp(0.5 * sum / static_cast<double>(qs.size())) * m).normalized();
  }
  return m;
}

struct Learned {
  AlignedDemos aligned;
  std::vector<Skill> fits;
  Promp promp;
};

Learned learn_set(const std::vector<Demonstration>& demos, const LearnParams& params, const PrompOptions& options) {
  Learned out;
  out.aligned = align_demonstrations(demos, options.alignment);
  const AlignedDemos& al = out.aligned;
  for (const Demonstration& d : al.demos) out.fits.push_back(fit_skill(d, params));
  Promp& p = out.promp;
  p.weights = WeightDistribution::of(out.fits);
  const std::size_t n = al.demos.size(), samples = al.t.size();
  const double tau = al.t.back();

  // The mean skill: the reference's fit with the mean parameters and the mean of the rest.
  Skill mean = with_parameters(out.fits[al.reference], p.weights.mean);
  mean.tau = tau;
  mean.demo_samples = samples;
  mean.orientation_weights.setZero();
  mean.euler_weights.setZero();
  mean.euler_start.setZero();
  mean.euler_goal.setZero();
  for (const Skill& f : out.fits) {
    mean.orientation_weights += f.orientation_weights / static_cast<double>(n);
    if (f.euler_weights.size() > 0) mean.euler_weights += f.euler_weights / static_cast<double>(n);
    mean.euler_start += f.euler_start / static_cast<double>(n);
    mean.euler_goal += f.euler_goal / static_cast<double>(n);
  }
  Demonstration mean_demo;
  mean_demo.t = al.t;
  mean.profile_u.resize(samples);
  mean.profile.resize(samples);
  p.profile_u.resize(samples);
  p.orientation_std.resize(samples);
  std::vector<Quat> at(n);
  for (std::size_t k = 0; k < samples; ++k) {
    Vec3 position = Vec3::Zero();
    double grip = 0;
    for (std::size_t d = 0; d < n; ++d) {
      at[d] = al.demos[d].orientation[k];
      position += al.demos[d].position[k] / static_cast<double>(n);
      grip += al.demos[d].grip[k] / static_cast<double>(n);
    }
    const Quat q = mean_orientation(at);
    Vec3 variance = Vec3::Zero();
    for (const Quat& x : at) variance += (2 * quat_log(q.conjugate() * x)).array().square().matrix();
    p.orientation_std[k] = (variance / static_cast<double>(std::max<std::size_t>(n - 1, 1))).cwiseSqrt();
    p.profile_u[k] = mean.profile_u[k] = al.t[k] / tau;
    mean.profile[k] = q;
    mean_demo.position.push_back(position);
    mean_demo.orientation.push_back(q);
    mean_demo.grip.push_back(grip);
  }
  make_hemisphere_continuous(mean.profile);
  mean.start_orientation = mean.profile.front();
  mean.goal_orientation = mean.profile.back();
  const ResponseTable table(mean);
  mean.extent = 0;
  for (std::size_t k = 0; k < samples; ++k)
    mean.extent = std::max(mean.extent, (position_at(table, p.weights.mean, mean.profile_u[k]) - mean.start).norm());

  p.grasp = grasp_timing(demos, al);
  mean.grip_initial = p.grasp.initial;
  mean.grip_events.clear();
  for (const GraspChange& c : p.grasp.changes) mean.grip_events.push_back({c.t / tau, c.value});
  mean.quality = measure_reproduction(mean, mean_demo);
  p.mean = std::move(mean);

  // Quality: alignment, spread, leave-one-out.
  PrompQuality& q = p.quality;
  q.demos = q.used = n;
  q.per_demo.resize(n);
  double cost = 0;
  for (std::size_t d = 0; d < n; ++d) {
    DemoQuality& dq = q.per_demo[d];
    dq.duration = demos[d].t.back() - demos[d].t.front();
    dq.alignment_cost = al.cost[d];
    if (d != al.reference) cost += al.cost[d] / static_cast<double>(n - 1);
  }
  q.alignment_cost = cost;
  for (std::size_t d : p.grasp.differing) q.per_demo[d].grasp_differs = true;
  const std::vector<double> distance = outlier_distances(al);
  for (std::size_t d = 0; d < n; ++d) {
    q.per_demo[d].outlier_distance = distance[d];
    q.per_demo[d].outlier = distance[d] > kOutlierSpreads;
  }
  q.start = spread_at(p, 0);
  q.middle = spread_at(p, 0.5);
  q.end = spread_at(p, 1);
  double loo_sum = 0;
  for (std::size_t d = 0; d < n; ++d) {
    Eigen::VectorXd others = Eigen::VectorXd::Zero(p.weights.mean.size());
    for (std::size_t j = 0; j < n; ++j)
      if (j != d) others += p.weights.samples[j] / static_cast<double>(n - 1);
    const Vec3 x0 = others.head<3>(), g = others.segment<3>(3);
    double extent = 0;
    for (std::size_t k = 0; k < samples; ++k)
      extent = std::max(extent, (position_at(table, others, p.profile_u[k]) - x0).norm());
    const Vec3 start = al.demos[d].position.front(), goal = al.demos[d].position.back();
    const SpatialScaling sc = spatial_scaling(g - x0, extent, goal - start);
    double sum = 0;
    for (std::size_t k = 0; k < samples; ++k) {
      const double u = p.profile_u[k];
      const Vec3 x = start + sc.transform * (position_at(table, others, u) - x0) + sc.residual * minimum_jerk(u);
      sum += (x - al.demos[d].position[k]).squaredNorm();
    }
    const double rmse = std::sqrt(sum / static_cast<double>(samples));
    q.per_demo[d].loo_rmse = rmse;
    loo_sum += rmse;
    q.loo_max = std::max(q.loo_max, rmse);
  }
  q.loo_rmse = loo_sum / static_cast<double>(n);
  p.aligned.t = al.t;
  p.aligned.reference = al.reference;
  p.aligned.cost = al.cost;
  for (const Demonstration& d : al.demos) {
    p.aligned.position.push_back(d.position);
    p.aligned.grip.push_back(d.grip);
  }
  p.aligned.used.assign(n, true);
  for (const DemoQuality& dq : q.per_demo) p.aligned.outlier.push_back(dq.outlier);
  return out;
}

}  // namespace

SpreadAt spread_at(const Promp& promp, double u) {
  const ResponseTable table(promp.mean);
  const SampleSpread s = mean_frame_spread(promp, table, u);
  return {s.position_std.norm(), s.orientation_std.norm()};
}

void check_promp_params(const LearnParams& params) {
  if (params.formulation != Formulation::scaled)
    throw InputError("formulation", "a distribution over several demonstrations is over the scaled form's "
                                    "parameters: use formulation=scaled (the default)");
}

Promp learn_promp(std::span<const Demonstration> demos, const LearnParams& params, const PrompOptions& options) {
  check_promp_params(params);
  std::vector<Demonstration> all(demos.begin(), demos.end());
  Learned first = learn_set(all, params, options);
  first.promp.used.resize(all.size());
  std::iota(first.promp.used.begin(), first.promp.used.end(), 0);
  first.promp.quality.reference = first.aligned.reference;
  if (!options.exclude_outliers) return std::move(first.promp);
  std::vector<Demonstration> kept;
  std::vector<std::size_t> used;
  for (std::size_t d = 0; d < all.size(); ++d)
    if (!first.promp.quality.per_demo[d].outlier) {
      kept.push_back(all[d]);
      used.push_back(d);
    }
  if (used.size() == all.size()) return std::move(first.promp);
  if (used.size() < 2)
    throw InputError("exclude_outliers", "leaves " + std::to_string(used.size()) +
                                             " demonstration; a distribution needs at least 2");
  Learned again = learn_set(kept, params, options);
  Promp& p = again.promp;
  p.used = used;
  for (std::size_t& d : p.grasp.differing) d = used[d];
  // The report keeps every input demonstration: the outliers' scores from the first pass.
  std::vector<DemoQuality> per_demo = first.promp.quality.per_demo;
  for (auto& dq : per_demo) dq.used = false;
  for (std::size_t k = 0; k < used.size(); ++k) {
    const bool outlier = per_demo[used[k]].outlier;
    const double distance = per_demo[used[k]].outlier_distance;
    per_demo[used[k]] = p.quality.per_demo[k];
    per_demo[used[k]].outlier = outlier;
    per_demo[used[k]].outlier_distance = distance;
  }
  p.quality.per_demo = std::move(per_demo);
  p.quality.demos = all.size();
  p.quality.used = used.size();
  p.quality.reference = used[again.aligned.reference];
  // Every input on the learned clock: the kept as the second pass aligned them, the left out warped
  // onto its reference (learn/promp/time_alignment.hpp).
  AlignedSet set;
  set.t = p.aligned.t;
  set.reference = p.quality.reference;
  set.position.resize(all.size());
  set.grip.resize(all.size());
  set.cost.assign(all.size(), 0);
  for (std::size_t k = 0; k < used.size(); ++k) {
    set.position[used[k]] = std::move(p.aligned.position[k]);
    set.grip[used[k]] = std::move(p.aligned.grip[k]);
    set.cost[used[k]] = p.aligned.cost[k];
  }
  const Demonstration& reference = kept[again.aligned.reference];
  for (std::size_t d = 0; d < all.size(); ++d) {
    if (std::find(used.begin(), used.end(), d) != used.end()) continue;
    const Warp w = warp_onto(reference, all[d], options.alignment);
    const Demonstration on_clock = resample(all[d], w.source_time, set.t);
    set.position[d] = on_clock.position;
    set.grip[d] = on_clock.grip;
    set.cost[d] = w.cost;
  }
  for (const DemoQuality& dq : p.quality.per_demo) {
    set.used.push_back(dq.used);
    set.outlier.push_back(dq.outlier);
  }
  p.aligned = std::move(set);
  return std::move(p);
}

}  // namespace mimic
