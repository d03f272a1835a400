// The simulator's targets: speed of the arm model and controller, of a free-space step, and of
// the paper's task (contact scene) against real time on one core. The task's trajectory is the
// one the product serves: the synthesized paper demo's ground-truth hand motion (gripper frame
// q_hand q_y(pi/2)), learned as a DMP and rolled out for the paper's first new start/goal pair.
#include <benchmark/benchmark.h>

#include <numbers>

#include "core/learn_params.hpp"
#include "core/geometry/rotation.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "learn/synth/scripts.hpp"
#include "sim/execution.hpp"

namespace {

using namespace mimic;
using namespace mimic::sim;
using namespace mimic::robot;

JointVector ready() {
  constexpr double pi = std::numbers::pi;
  return (JointVector() << 0, -pi / 4, 0, -3 * pi / 4, 0, pi / 2, pi / 4).finished();
}

const Trajectory& paper_pair_trajectory() {
  static const Trajectory t = [] {
    Demonstration demo;
    for (const synth::ScriptFrame& f : synth::sample_script(synth::paper_keyframes(), 30)) {
      demo.t.push_back(f.t);
      demo.position.push_back(f.pose.wrist.translation());
      demo.orientation.push_back(gripper_from_hand(Quat(f.pose.wrist.linear())));
      demo.grip.push_back(f.closure >= 0.5 ? 1 : 0);
    }
    const SkillModel model(learn_skill(demo, LearnParams{}));
    RolloutRequest request;
    request.start = Vec3(0.37, -0.34, 0.22);
    request.goal = Vec3(0.51, 0.11, 0.31);
    return rollout(model, request);
  }();
  return t;
}

void BM_ArmModelForControl(benchmark::State& state) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  const JointVector q = ready(), qd = JointVector::Constant(0.3);
  for (auto _ : state) {
    forward_kinematics(m, d, q);
    benchmark::DoNotOptimize(tool_jacobian(m, d));
    benchmark::DoNotOptimize(mass_matrix(m, d, q));
    benchmark::DoNotOptimize(coriolis_torques(m, d, q, qd));
    benchmark::DoNotOptimize(gravity_torques(m, d, q));
  }
}
BENCHMARK(BM_ArmModelForControl);

void BM_ImpedanceControllerTick(benchmark::State& state) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  ImpedanceController c(m);
  const JointVector q = ready();
  c.reset(q, gravity_torques(m, d, q));
  CartesianTarget target;
  target.position = forward_kinematics(m, d, q).translation() + Vec3(0.01, 0, 0);
  target.orientation = Quat(forward_kinematics(m, d, q).linear());
  for (auto _ : state) benchmark::DoNotOptimize(c.update(q, JointVector::Zero(), target));
}
BENCHMARK(BM_ImpedanceControllerTick);

// One 1 ms step of the plant with the controller, no scene.
void BM_FreeSpaceStep(benchmark::State& state) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  PandaSim sim(panda_description());
  sim.set_arm_state(ready(), JointVector::Zero());
  sim.set_finger_position(0.04);
  ImpedanceController c(m);
  c.reset(ready(), gravity_torques(m, d, ready()));
  CartesianTarget target;
  target.position = forward_kinematics(m, d, ready()).translation();
  target.orientation = Quat(forward_kinematics(m, d, ready()).linear());
  for (auto _ : state) {
    sim.apply_arm_torque(c.update(sim.q(), sim.qd(), target));
    sim.set_gripper_target(0.04, 20);
    sim.step();
  }
  state.counters["real_time_factor"] = benchmark::Counter(1e-3 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FreeSpaceStep);

// The whole paper task in its contact scene (pick, carry, place; 0.5 s settle and 1.5 s hold).
void BM_PaperTask(benchmark::State& state) {
  const Trajectory& t = paper_pair_trajectory();
  const Scene scene = paper_scene(t);
  ExecutionOptions o;
  o.sim.solver_iterations = static_cast<int>(state.range(0));
  double simulated = 0;
  bool success = true;
  for (auto _ : state) {
    const ExecutionReport r = execute(t, scene, o);
    simulated += r.simulated_time;
    success &= r.success;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["success"] = success ? 1 : 0;
  if (!success) state.SkipWithError("the paper task failed");
}
// Argument: the constraint solver's iterations (the default, 30, first).
BENCHMARK(BM_PaperTask)->Arg(30)->Arg(20)->Arg(10)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
