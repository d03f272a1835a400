// Time alignment (learn/promp/dtw.hpp, time_alignment.hpp) and the linear form of the DMP
// (learn/promp/response_table.hpp) the distribution rests on.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/dmp/fit.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/promp/dtw.hpp"
#include "learn/promp/response_table.hpp"
#include "learn/promp/time_alignment.hpp"
#include "learn/promp/weight_distribution.hpp"
#include "learn/synth/varied_task.hpp"

using namespace mimic;

TEST(Dtw, IdenticalSequencesPairDiagonally) {
  const std::vector<double> a = {0, 1, 2, 3, 4};
  const WarpPath p = dynamic_time_warp(5, 5, [&](std::size_t i, std::size_t j) { return std::abs(a[i] - a[j]); });
  ASSERT_EQ(p.pairs.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(p.pairs[k], std::make_pair(k, k));
  EXPECT_EQ(p.cost, 0);
}

TEST(Dtw, AStallIsAbsorbed) {
  const std::vector<double> a = {0, 1, 2, 3}, b = {0, 1, 1, 1, 2, 3};
  const WarpPath p = dynamic_time_warp(4, 6, [&](std::size_t i, std::size_t j) { return std::abs(a[i] - b[j]); });
  EXPECT_EQ(p.cost, 0);
  EXPECT_EQ(p.pairs.front(), std::make_pair(std::size_t{0}, std::size_t{0}));
  EXPECT_EQ(p.pairs.back(), std::make_pair(std::size_t{3}, std::size_t{5}));
}

TEST(TimeAlignment, RecoversAnUnevenPaceOnOnePath) {
  // Two demonstrations of one path, one 20 % slower with an uneven pace: aligned, they coincide.
  synth::VariedTask task;
  task.variations = {{Vec3::Zero(), 4.0, 0.0, 0, false}, {Vec3::Zero(), 4.8, 0.3, 0, false}};
  const auto demos = task.demonstrations();
  const AlignedDemos al = align_demonstrations(demos);
  EXPECT_EQ(al.reference, 0u);
  EXPECT_NEAR(al.t.back(), 4.4, 1e-9);  // the mean duration
  double worst = 0;
  for (std::size_t k = 0; k < al.t.size(); ++k)
    worst = std::max(worst, (al.demos[0].position[k] - al.demos[1].position[k]).norm());
  EXPECT_LT(worst, 0.003);
  for (std::size_t k = 1; k < al.t.size(); ++k) EXPECT_GT(al.t[k], al.t[k - 1]);
  // The warp: the slower demo's own time at the reference's phase u is time_at(1, u).
  for (std::size_t k = 0; k < al.t.size(); k += 10) {
    double lo = 0, hi = 1;  // phase of the reference sample
    for (int it = 0; it < 60; ++it) ((task.time_at(0, 0.5 * (lo + hi)) < demos[0].t[k]) ? lo : hi) = 0.5 * (lo + hi);
    EXPECT_NEAR(al.source_time[1][k], task.time_at(1, lo), 0.06) << "k=" << k;
  }
}

TEST(TimeAlignment, OrientationAndGraspTakePart) {
  // Two demonstrations that stand still in position while they turn and grasp: only orientation and
  // grip can pair their samples.
  Demonstration a, b;
  for (int k = 0; k <= 60; ++k) {
    const double u = k / 60.0, ub = std::pow(u, 2);
    a.t.push_back(u * 2);
    b.t.push_back(u * 2);
    a.position.push_back(Vec3(0.4, 0, 0.3));
    b.position.push_back(Vec3(0.4, 0, 0.3));
    a.orientation.push_back(Quat(Eigen::AngleAxisd(u, Vec3::UnitZ())));
    b.orientation.push_back(Quat(Eigen::AngleAxisd(ub, Vec3::UnitZ())));
    a.grip.push_back(u > 0.5);
    b.grip.push_back(ub > 0.5);
  }
  const std::vector<Demonstration> demos{a, b};
  const AlignedDemos al = align_demonstrations(demos);
  for (std::size_t k = 0; k < al.t.size(); ++k)
    EXPECT_LT(angular_distance(al.demos[0].orientation[k], al.demos[1].orientation[k]), 0.05) << k;
}

TEST(TimeAlignment, FewerThanTwoOrAnInvalidDemoIsRefused) {
  const auto demos = synth::five_demo_task().demonstrations();
  EXPECT_THROW(align_demonstrations(std::span(demos).first(1)), InputError);
  auto bad = demos;
  bad[1].t[3] = bad[1].t[2];
  try {
    align_demonstrations(bad);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "demos");
    EXPECT_NE(std::string(e.what()).find("demonstration 1"), std::string::npos);
  }
}

TEST(ResponseTable, IsTheRolloutAsALinearFunctionOfItsParameters) {
  const Demonstration demo = synth::five_demo_task().demonstration(0);
  const Skill skill = fit_skill(demo, LearnParams{});
  const ResponseTable table(skill);
  const Eigen::VectorXd theta = parameters_of(skill);
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  const Trajectory traj = rollout(SkillModel(skill), r);
  const int b = table.bases();
  double worst = 0;
  for (std::size_t k = 0; k < traj.size(); k += 7) {
    const Eigen::RowVectorXd j = table.row(traj.samples[k].t / skill.tau);
    for (int a = 0; a < 3; ++a) {
      const double x = j[0] * theta[a] + j[1] * theta[3 + a] + j.tail(b).dot(theta.segment(6 + a * b, b));
      worst = std::max(worst, std::abs(x - traj.samples[k].position[a]));
    }
  }
  EXPECT_LT(worst, 1e-5);
}
