// DMP benchmarks on the smooth 2 s, 30 Hz 3D demo with 30 basis functions.
// Targets (issue "Foundation"): fit <= 0.1 ms; rollout of 2000 steps at 1 kHz with position +
// quaternion DMP <= 0.2 ms on one core; reproduction RMSE <= 0.2 mm; goal error at tau for a
// shifted start and goal <= 0.1 mm; quaternion goal error <= 0.01 deg for a goal 20 deg beyond.
// Run: build/release/bench/bench_dmp --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <numbers>

#include "learn/dmp/fit.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "tests/support/smooth_demo.hpp"

using namespace mimic;

namespace {

LearnParams params(Formulation f, OrientationMode o) {
  LearnParams p;
  p.formulation = f;
  p.orientation = o;
  return p;
}

void BM_Fit(benchmark::State& state) {
  const Demonstration demo = fixtures::smooth_demo();
  const LearnParams p = params(Formulation::modified, OrientationMode::dmp);
  for (auto _ : state) benchmark::DoNotOptimize(fit_skill(demo, p));
}
BENCHMARK(BM_Fit)->Unit(benchmark::kMicrosecond);

void BM_CompileModel(benchmark::State& state) {
  const Skill skill = fit_skill(fixtures::smooth_demo(), params(Formulation::modified, OrientationMode::dmp));
  for (auto _ : state) benchmark::DoNotOptimize(SkillModel(skill));
}
BENCHMARK(BM_CompileModel)->Unit(benchmark::kMicrosecond);

void rollout_2000_steps(benchmark::State& state, OrientationMode mode) {
  const SkillModel model(fit_skill(fixtures::smooth_demo(), params(Formulation::modified, mode)));
  RolloutRequest req;
  req.start = model.skill().start + Vec3(0.1, -0.05, 0.02);
  req.goal = model.skill().goal + Vec3(-0.05, 0.1, 0);
  req.dt = 1e-3;
  req.continue_past_tau = false;  // exactly 2000 steps (2001 samples) over tau = 2 s
  Trajectory out;
  for (auto _ : state) {
    rollout_into(model, req, out);
    benchmark::DoNotOptimize(out.samples.data());
  }
  state.counters["steps"] = static_cast<double>(out.size() - 1);
}
void BM_Rollout2000_PositionAndQuaternionDmp(benchmark::State& s) { rollout_2000_steps(s, OrientationMode::dmp); }
void BM_Rollout2000_PositionAndReplay(benchmark::State& s) { rollout_2000_steps(s, OrientationMode::replay); }
BENCHMARK(BM_Rollout2000_PositionAndQuaternionDmp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rollout2000_PositionAndReplay)->Unit(benchmark::kMicrosecond);

// Accuracy figures as counters (one iteration each; the time is irrelevant).
void BM_Accuracy(benchmark::State& state) {
  const auto form = static_cast<Formulation>(state.range(0));
  const Demonstration demo = fixtures::smooth_demo();
  Skill skill;
  for (auto _ : state) skill = learn_skill(demo, params(form, OrientationMode::dmp));
  const SkillModel model(skill);
  RolloutRequest req;
  req.start = skill.start + Vec3(0.1, -0.05, 0.02);
  req.goal = skill.goal + Vec3(-0.05, 0.1, 0);
  req.dt = 1e-3;
  req.continue_past_tau = false;
  const double goal_error = (rollout(model, req).samples.back().position - *req.goal).norm();
  const Vec3 axis = rotation_between(skill.start_orientation, skill.goal_orientation).normalized();
  RolloutRequest rot;
  rot.dt = 1e-3;
  rot.continue_past_tau = false;
  rot.goal_orientation = quat_exp(0.5 * 20 * std::numbers::pi / 180 * axis) * skill.goal_orientation;
  const double rot_error = angular_distance(rollout(model, rot).samples.back().orientation, *rot.goal_orientation);
  state.SetLabel(to_string(form));
  state.counters["reproduction_rmse_mm"] = skill.quality.reproduction_rmse * 1e3;
  state.counters["reproduction_max_mm"] = skill.quality.reproduction_max * 1e3;
  state.counters["goal_error_at_tau_mm"] = goal_error * 1e3;
  state.counters["quat_goal_error_deg"] = rot_error * 180 / std::numbers::pi;
}
BENCHMARK(BM_Accuracy)
    ->Arg(static_cast<int>(Formulation::original))
    ->Arg(static_cast<int>(Formulation::modified))
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
