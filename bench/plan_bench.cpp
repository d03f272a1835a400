// A trajectory within the Panda's limits, as mimicd serves bench/trajectory_load.sh's requests:
// the example skill (examples/pick-and-place.csv), 4 s at 100 Hz for random start/goal pairs.
// The rollout alone, then planned within the limits: the Cartesian check only, and with the
// joint path (inverse kinematics along the trajectory) and the joint limits. And the parts:
// one start configuration, one joint path, one limit check.
// Run: build/release/bench/bench_plan --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <sstream>

#include "core/csv/demonstration_csv.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "plan/limited_rollout.hpp"
#include "robot/limit_check.hpp"
#include "robot/path_ik.hpp"
#include "robot/tool_frame.hpp"

using namespace mimic;

namespace {

const SkillModel& example() {
  static const SkillModel m = [] {
    std::ifstream in(MIMIC_EXAMPLE_CSV);
    std::stringstream text;
    text << in.rdbuf();
    return SkillModel(learn_skill(demonstration_from_csv(text.str()), LearnParams{}));
  }();
  return m;
}

// The pairs of bench/write_targets.py's range.
std::vector<RolloutRequest> requests() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<RolloutRequest> out;
  for (int i = 0; i < 64; ++i) {
    RolloutRequest r;
    r.start = Vec3(0.35 + 0.2 * u(rng), -0.35 + 0.1 * u(rng), 0.2 + 0.1 * u(rng));
    r.goal = Vec3(0.45 + 0.1 * u(rng), 0.1 + 0.2 * u(rng), 0.28 + 0.06 * u(rng));
    r.duration = 4;
    r.dt = 0.01;
    r.continue_past_tau = false;
    out.push_back(r);
  }
  return out;
}

void plan(benchmark::State& state, bool limits, bool joints) {
  const auto reqs = requests();
  plan::PlanOptions o;
  o.limits = limits;
  o.check.joint_check = joints;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(plan::plan_trajectory(example(), reqs[i++ % reqs.size()], robot::Robot::panda(), o));
}
void BM_Rollout_4s_100Hz(benchmark::State& s) { plan(s, false, false); }
void BM_Plan_CartesianLimits(benchmark::State& s) { plan(s, true, false); }
void BM_Plan_AllLimits(benchmark::State& s) { plan(s, true, true); }
BENCHMARK(BM_Rollout_4s_100Hz)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_CartesianLimits)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_AllLimits)->Unit(benchmark::kMicrosecond);

// bench/write_targets.py's five obstacles for a request (a cup under the middle of its carry,
// spheres, a box and a cylinder beside it), best_effort: a fresh plan around them, as mimicd
// makes one for a request it has not seen (docs/performance.md#obstacles).
std::vector<Obstacle> five_obstacles(const Vec3& s, const Vec3& g) {
  const Vec3 mid = 0.5 * (s + g);
  const double top = mid.z() - 0.02;
  std::vector<Obstacle> o(5);
  o[0].shape = Obstacle::Shape::cylinder, o[0].centre = Vec3(mid.x(), mid.y(), top / 2), o[0].radius = 0.04, o[0].half_height = top / 2;
  o[1].shape = Obstacle::Shape::sphere, o[1].centre = mid + Vec3(0.25, 0, 0), o[1].radius = 0.05;
  o[2].shape = Obstacle::Shape::box, o[2].centre = Vec3(mid.x() - 0.25, mid.y(), 0.1), o[2].half_extents = Vec3(0.05, 0.1, 0.1),
  o[2].yaw = 0.3;
  o[3].shape = Obstacle::Shape::sphere, o[3].centre = g + Vec3(0, 0.2, 0.1), o[3].radius = 0.04, o[3].margin = 0.01;
  o[4].shape = Obstacle::Shape::cylinder, o[4].centre = Vec3(s.x() + 0.2, s.y(), 0.1), o[4].radius = 0.05, o[4].half_height = 0.1;
  return o;
}
void BM_Plan_FiveObstacles(benchmark::State& state) {
  const auto reqs = requests();
  std::vector<plan::PlanOptions> options(reqs.size());
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    options[k].obstacles.obstacles = five_obstacles(*reqs[k].start, *reqs[k].goal);
    options[k].obstacles.best_effort = true;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % reqs.size();
    benchmark::DoNotOptimize(plan::plan_trajectory(example(), reqs[k], robot::Robot::panda(), options[k]));
  }
}
BENCHMARK(BM_Plan_FiveObstacles)->Unit(benchmark::kMicrosecond);

void BM_Parts(benchmark::State& state) {
  const auto reqs = requests();
  const robot::Robot& panda = robot::Robot::panda();
  const Trajectory t = rollout(example(), reqs[0]);
  Eigen::Isometry3d first = Eigen::Isometry3d::Identity();
  first.translation() = t.samples[0].position;
  first.linear() = robot::tcp_from_gripper(t.samples[0].orientation).toRotationMatrix();
  const robot::JointVector q0 = robot::start_configuration(panda, first)->q;
  const robot::JointPath path = robot::joint_path(panda, t, q0);
  for (auto _ : state) {
    switch (state.range(0)) {
      case 0: benchmark::DoNotOptimize(robot::start_configuration(panda, first)); break;
      case 1: benchmark::DoNotOptimize(robot::joint_path(panda, t, q0)); break;
      case 2: benchmark::DoNotOptimize(robot::RateProfile(panda, t, &path).least_factor()); break;
    }
  }
  state.SetLabel(state.range(0) == 0 ? "start configuration" : state.range(0) == 1 ? "joint path, 401 samples" : "rates + least factor");
}
BENCHMARK(BM_Parts)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
