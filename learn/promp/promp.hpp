#pragma once
// A skill learned from several demonstrations: a probabilistic movement primitive over the scaled
// DMP's parameters (Paraschos et al., NeurIPS 2013; docs/promp.md).
//
// The demonstrations are aligned in time (learn/promp/time_alignment.hpp), one DMP is fit to each
// (learn/dmp/fit.hpp, as for a single demonstration), and their parameters' mean and covariance
// (learn/promp/weight_distribution.hpp) are the distribution. `mean` is an ordinary Skill (the mean
// parameters, the mean orientation profile, the median grasp schedule): it rolls out, generalizes
// to a new start and goal and goes through the robot's limits as any one-demonstration skill does.
#include <span>
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/skill.hpp"
#include "learn/promp/grasp_timing.hpp"
#include "learn/promp/time_alignment.hpp"
#include "learn/promp/weight_distribution.hpp"

namespace mimic {

struct PrompOptions {
  AlignmentOptions alignment;
  bool exclude_outliers = false;  // learn again without the demonstrations flagged as outliers
};

struct DemoQuality {
  double duration = 0;         // seconds, as recorded
  double alignment_cost = 0;   // metres: mean pair cost of its warp onto the reference
  double outlier_distance = 0; // in the others' spreads (learn/promp/outliers.hpp)
  bool outlier = false;
  bool used = true;            // learned from (false: excluded as an outlier)
  double loo_rmse = 0;         // metres: the others' mean sent to its start and goal, against it
  bool grasp_differs = false;  // its grasp schedule is not the one learned
};

struct SpreadAt {
  double position = 0;     // metres: the norm of the per-axis standard deviations
  double orientation = 0;  // radians: the same for the rotation
};

struct PrompQuality {
  std::size_t demos = 0, used = 0;
  double alignment_cost = 0;  // metres: mean over the demonstrations aligned onto the reference
  std::size_t reference = 0;  // input index of the alignment's reference
  SpreadAt start, middle, end;
  double loo_rmse = 0, loo_max = 0;  // metres: mean and worst of the demonstrations' leave-one-out errors
  std::vector<DemoQuality> per_demo;  // by input index
};

// The input demonstrations as learning aligned them (docs/promp.md, "Stored and served"), by input
// index, on the learned clock `t` (the kept demonstrations' when outliers were excluded; an excluded
// one is warped onto the learned reference and sampled on that clock). In their own frame.
struct AlignedSet {
  std::vector<double> t;
  std::size_t reference = 0;  // input index
  std::vector<std::vector<Vec3>> position;
  std::vector<std::vector<double>> grip;
  std::vector<double> cost;  // metres: mean pair cost of its warp onto the reference
  std::vector<bool> used, outlier;  // as the quality report's per_demo says
  bool empty() const { return t.empty(); }
};

struct Promp {
  Skill mean;
  WeightDistribution weights;
  // Per sample of the common clock (phase u = t / mean.tau): the orientation's standard deviation
  // about the tool's own axes (radians), from the aligned demonstrations.
  std::vector<double> profile_u;
  std::vector<Vec3> orientation_std;
  GraspTiming grasp;
  std::vector<std::size_t> used;  // input indices learned from
  PrompQuality quality;
  AlignedSet aligned;  // empty when read from a distribution stored before it was kept
};

// What learn_promp refuses of the params alone, before any demonstration is read (a server checks it
// at the request): InputError naming "formulation" for another than the scaled form.
void check_promp_params(const LearnParams& params);

// Throws InputError: "demos" (fewer than 2, an invalid one), "formulation" (the distribution is over
// the scaled form's parameters), or what fit_skill throws.
Promp learn_promp(std::span<const Demonstration> demos, const LearnParams& params, const PrompOptions& options = {});

// The spread of the mean-frame path at phase u (no request: the demonstrations' own frame).
SpreadAt spread_at(const Promp& promp, double u);

}  // namespace mimic
