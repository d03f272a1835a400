// bench_promp: learning one skill from several demonstrations (learn/promp/, docs/promp.md): five
// synthesized demonstrations of about 4 s at 30 Hz (learn/synth/varied_task.hpp), aligned, fit,
// their distribution and its quality report; and the parts a served request adds (the spread of a
// 4 s trajectory at 100 Hz, one via-point, the band given a via-point, the stored distribution parsed
// back). Target: learning <= 50 ms (issue 36).
#include <benchmark/benchmark.h>

#include "learn/dmp/rollout.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/promp_json.hpp"
#include "learn/promp/served_spread.hpp"
#include "learn/promp/via_points.hpp"
#include "learn/synth/varied_task.hpp"

using namespace mimic;

namespace {

const std::vector<Demonstration>& demos() {
  static const auto d = synth::five_demo_task().demonstrations();
  return d;
}

void BM_LearnFromFiveDemos(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(learn_promp(demos(), LearnParams{}));
}
BENCHMARK(BM_LearnFromFiveDemos)->Unit(benchmark::kMillisecond);

void BM_AlignFiveDemos(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(align_demonstrations(demos()));
}
BENCHMARK(BM_AlignFiveDemos)->Unit(benchmark::kMillisecond);

void BM_ServedSpread(benchmark::State& state) {
  const Promp p = learn_promp(demos(), LearnParams{});
  const RolloutRequest r;
  const Trajectory traj = rollout(SkillModel(p.mean), r);
  for (auto _ : state) benchmark::DoNotOptimize(served_spread(p, r, traj));
}
BENCHMARK(BM_ServedSpread)->Unit(benchmark::kMillisecond);

void BM_ViaPoint(benchmark::State& state) {
  const Promp p = learn_promp(demos(), LearnParams{});
  const RolloutRequest r;
  const ViaPoint v{2.0, Vec3(0.45, 0.0, 0.3), 0};
  for (auto _ : state) benchmark::DoNotOptimize(condition_on(p, std::span(&v, 1), r));
}
BENCHMARK(BM_ViaPoint)->Unit(benchmark::kMillisecond);

// spread=1 with a via-point: the conditioned distribution and its band over the conditioned 4 s
// trajectory at 100 Hz (a full covariance through J at every sample).
void BM_ConditionedSpread(benchmark::State& state) {
  const Promp p = learn_promp(demos(), LearnParams{});
  const RolloutRequest r;
  const ViaPoint v{2.0, Vec3(0.45, 0.0, 0.3), 0};
  const ConditionedDistribution given = condition_distribution(p, std::span(&v, 1), r);
  const Trajectory traj = rollout(SkillModel(given.mean), r);
  for (auto _ : state) {
    benchmark::DoNotOptimize(condition_distribution(p, std::span(&v, 1), r));
    benchmark::DoNotOptimize(served_spread(p, given, r, traj));
  }
}
BENCHMARK(BM_ConditionedSpread)->Unit(benchmark::kMillisecond);

// What a spread or via request cost before distributions were kept (server/data/version_memo.hpp):
// the stored document parsed back, its aligned demos skipped as the server skips them.
void BM_ParseStoredDistribution(benchmark::State& state) {
  const Promp p = learn_promp(demos(), LearnParams{});
  const std::string document = distribution_json(p).dump();
  for (auto _ : state) {
    const Json j = Json::parse(document, [](int depth, Json::parse_event_t event, const Json& parsed) {
      return !(depth == 1 && event == Json::parse_event_t::key && parsed == "aligned");
    });
    benchmark::DoNotOptimize(promp_from_json(j, p.mean));
  }
  state.counters["document_kB"] = static_cast<double>(document.size()) / 1000;
}
BENCHMARK(BM_ParseStoredDistribution)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
