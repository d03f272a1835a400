// DMP benchmarks on the smooth 2 s, 30 Hz 3D demo with 30 basis functions.
// Targets (issues "Foundation", "Defaults that work"): fit <= 0.1 ms; rollout of 2000 steps at
// 1 kHz with position + quaternion DMP <= 0.2 ms on one core; with the default (scaled) form,
// reproduction RMSE <= 0.2 mm, goal error at tau for a shifted start and goal <= 0.5 mm and a
// default rollout <= 1.1 tau; quaternion goal error <= 0.01 deg for a goal 20 deg beyond; the
// orientation modes (replay, quaternion DMP, Euler-angle DMP) compared.
// Run: build/release/bench/bench_dmp --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <numbers>

#include "learn/dmp/fit.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/dmp/spatial_scaling.hpp"
#include "tests/support/generalization.hpp"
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
  const LearnParams p = params(Formulation::scaled, OrientationMode::dmp);
  for (auto _ : state) benchmark::DoNotOptimize(fit_skill(demo, p));
}
BENCHMARK(BM_Fit)->Unit(benchmark::kMicrosecond);

void BM_CompileModel(benchmark::State& state) {
  const Skill skill = fit_skill(fixtures::smooth_demo(), params(Formulation::scaled, OrientationMode::dmp));
  for (auto _ : state) benchmark::DoNotOptimize(SkillModel(skill));
}
BENCHMARK(BM_CompileModel)->Unit(benchmark::kMicrosecond);

void rollout_2000_steps(benchmark::State& state, OrientationMode mode) {
  const SkillModel model(fit_skill(fixtures::smooth_demo(), params(Formulation::scaled, mode)));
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
void BM_Rollout2000_PositionAndEulerDmp(benchmark::State& s) { rollout_2000_steps(s, OrientationMode::euler); }
BENCHMARK(BM_Rollout2000_PositionAndEulerDmp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rollout2000_PositionAndQuaternionDmp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rollout2000_PositionAndReplay)->Unit(benchmark::kMicrosecond);

// Accuracy figures as counters (one iteration each; the time is irrelevant), per formulation:
// docs/dmp.md's comparison table (docs/dmp.md says what each measure is).
void BM_Accuracy(benchmark::State& state) {
  const auto form = static_cast<Formulation>(state.range(0));
  const Demonstration demo = fixtures::smooth_demo();
  Skill skill;
  for (auto _ : state) skill = learn_skill(demo, params(form, OrientationMode::dmp));
  const SkillModel model(skill);
  const auto shifted = fixtures::generalize(model, demo, skill.start + Vec3(0.1, -0.05, 0.02),
                                            skill.goal + Vec3(-0.05, 0.1, 0));
  const Vec3 a = skill.goal - skill.start;
  const auto mirrored = fixtures::generalize(model, demo, skill.start, skill.start - a,
                                             rotation_onto(-a, a));
  const Vec3 axis = rotation_between(skill.start_orientation, skill.goal_orientation).normalized();
  RolloutRequest rot;
  rot.dt = 1e-3;
  rot.continue_past_tau = false;
  rot.goal_orientation = quat_exp(0.5 * 20 * std::numbers::pi / 180 * axis) * skill.goal_orientation;
  const double rot_error = angular_distance(rollout(model, rot).samples.back().orientation, *rot.goal_orientation);
  state.SetLabel(to_string(form));
  state.counters["reproduction_rmse_mm"] = skill.quality.reproduction_rmse * 1e3;
  state.counters["shifted_goal_error_at_tau_mm"] = shifted.goal_error_at_tau * 1e3;
  state.counters["shifted_duration_over_tau"] = shifted.duration_over_tau;
  state.counters["shifted_goal_distance_left_mm"] = shifted.goal_distance * 1e3;
  state.counters["mirrored_goal_error_at_tau_mm"] = mirrored.goal_error_at_tau * 1e3;
  state.counters["mirrored_shape_error_mm"] = mirrored.shape_error * 1e3;
  state.counters["quat_goal_error_deg"] = rot_error * 180 / std::numbers::pi;
  // The loop, its goal 1 mm from its start: the loop kept (shape error against the demo's loop
  // moved to the start) and no blow-up (extent against the demo's).
  try {
    const Demonstration loop = fixtures::loop_demo();
    const Skill loop_skill = learn_skill(loop, params(form, OrientationMode::replay));
    const auto near = fixtures::generalize(SkillModel(loop_skill), loop, loop_skill.start,
                                           loop_skill.start + Vec3(0.001, 0, 0));
    state.counters["loop_goal_error_at_tau_mm"] = near.goal_error_at_tau * 1e3;
    state.counters["loop_shape_error_mm"] = near.shape_error * 1e3;
    state.counters["loop_extent_ratio"] = near.extent / loop_skill.extent;
  } catch (const std::exception&) {
    state.counters["loop_refused"] = 1;  // the original form refuses an axis that barely moves
  }
}
BENCHMARK(BM_Accuracy)
    ->Arg(static_cast<int>(Formulation::original))
    ->Arg(static_cast<int>(Formulation::modified))
    ->Arg(static_cast<int>(Formulation::scaled))
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The orientation modes compared (docs/dmp.md#orientation), as counters: on a hand that turns
// 50 deg in yaw with its pitch 10 -> 30 deg (case 0), one whose pitch passes 90 deg
// (60 -> 120, case 1), and a hand that tips over, passing 2 deg (case 2) and 0.5 deg (case 3)
// from pointing straight down (fixtures::hand_tip_over_demo). reproduction_deg: RMS against the demo; goal_<axis>_deg: the error at tau
// for a goal 20 deg beyond the demo's about the world axis; path_<axis>: the angle the rollout
// turns through, over the demo's (1 when it keeps the demo's amount of turning).
double turned(const Trajectory& t) {
  double sum = 0;
  for (std::size_t i = 1; i < t.size(); ++i) sum += angular_distance(t.samples[i - 1].orientation, t.samples[i].orientation);
  return sum;
}

void BM_OrientationModes(benchmark::State& state) {
  const auto mode = static_cast<OrientationMode>(state.range(0));
  const Demonstration demo = state.range(1) == 0   ? fixtures::hand_turn_demo(10, 30)
                             : state.range(1) == 1 ? fixtures::hand_turn_demo(60, 120)
                                                   : fixtures::hand_tip_over_demo(state.range(1) == 2 ? 2 : 0.5);
  Skill skill;
  for (auto _ : state) skill = learn_skill(demo, params(Formulation::scaled, mode));
  const SkillModel model(skill);
  const char* cases[] = {" pitch 10..30", " pitch 60..120", " tips over 2 deg from vertical",
                         " tips over 0.5 deg from vertical"};
  state.SetLabel(std::string(to_string(mode)) + cases[state.range(1)]);
  RolloutRequest r;
  r.dt = 1e-3;
  r.continue_past_tau = false;
  const double demo_turn = turned(rollout(SkillModel(learn_skill(demo, params(Formulation::scaled, OrientationMode::replay))), r));
  state.counters["reproduction_deg"] = skill.quality.orientation_rmse_deg;
  if (mode == OrientationMode::replay) return;  // replay takes no goal orientation
  for (const auto& [name, axis] : {std::pair{"x", Vec3(1, 0, 0)}, std::pair{"z", Vec3(0, 0, 1)}}) {
    RolloutRequest goal = r;
    goal.goal_orientation = quat_exp(0.5 * 20 * std::numbers::pi / 180 * axis) * skill.goal_orientation;
    const Trajectory t = rollout(model, goal);
    state.counters[std::string("goal_") + name + "_deg"] =
        angular_distance(t.samples.back().orientation, *goal.goal_orientation) * 180 / std::numbers::pi;
    state.counters[std::string("path_") + name] = turned(t) / demo_turn;
  }
}
BENCHMARK(BM_OrientationModes)
    ->ArgsProduct({{static_cast<int>(OrientationMode::replay), static_cast<int>(OrientationMode::dmp),
                    static_cast<int>(OrientationMode::euler)},
                   {0, 1, 2, 3}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
