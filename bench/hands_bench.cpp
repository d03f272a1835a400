// bench_hands: the MediaPipe Hands pipeline end to end on a 640x480 frame (image in memory):
// static mode with one hand, static mode with no hand (palm detector only), tracking mode
// (landmark model + crop) on 1 and 2 threads, and the process's peak memory.
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <fstream>
#include <string>

#include "learn/hands/hand_landmarker.hpp"
#include "learn/imageio/image_file.hpp"

namespace {

using namespace mimic::hands;
using mimic::RgbImage;

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// thumbs_up.jpg (420x420, one hand) on a dark 640x480 frame: the same pixels as the derived
// test image thumbs_up_landscape.png, which bench/hands_vs_oracle.sh gives the official runtime.
const RgbImage& frame_with_hand() {
  static const RgbImage frame = [] {
    const auto photo = read_image(env_or("MIMIC_TESTDATA_DIR", MIMIC_TESTDATA_DIR_DEFAULT) + "/hands/thumbs_up.jpg");
    RgbImage f;
    f.width = 640, f.height = 480;
    f.pixels.assign(640 * 480 * 3, 40);
    for (int y = 0; y < photo.height && y + 30 < 480; ++y)
      std::copy_n(photo.pixels.data() + static_cast<std::size_t>(y) * photo.width * 3, photo.width * 3,
                  f.pixels.data() + (static_cast<std::size_t>(y + 30) * 640 + 200) * 3);
    return f;
  }();
  return frame;
}

std::shared_ptr<const HandModels> full_models() {
  static const auto m = HandModels::load(env_or("MIMIC_MODELS_DIR", MIMIC_MODELS_DIR_DEFAULT), ModelComplexity::full);
  return m;
}

// Resident memory from /proc/self/status, in MB: "VmHWM" (peak), "RssAnon" (heap and stacks:
// models, arenas) and "RssFile" (mapped code of the shared libraries, OpenCV's codecs above all).
double status_mb(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  return 0;
}
const double kAnonAtStart = status_mb("RssAnon");

void report_memory(benchmark::State& state) {
  state.counters["peak_rss_MB"] = status_mb("VmHWM");
  state.counters["anon_MB"] = status_mb("RssAnon");
  state.counters["pipeline_anon_MB"] = status_mb("RssAnon") - kAnonAtStart;
  state.counters["libs_MB"] = status_mb("RssFile");
}

void BM_StaticOneHand640x480(benchmark::State& state) {
  HandLandmarker landmarker(full_models());
  const auto view = frame_with_hand().view();
  if (landmarker.detect(view).hands.size() != 1) state.SkipWithError("expected one hand");
  for (auto _ : state) benchmark::DoNotOptimize(landmarker.detect(view));
  report_memory(state);
}
BENCHMARK(BM_StaticOneHand640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StaticNoHand640x480(benchmark::State& state) {
  HandLandmarker landmarker(full_models());
  const auto empty = read_image(env_or("MIMIC_TESTDATA_DIR", MIMIC_TESTDATA_DIR_DEFAULT) + "/hands/nohand_gray_640x480.png");
  for (auto _ : state) benchmark::DoNotOptimize(landmarker.detect(empty.view()));
}
BENCHMARK(BM_StaticNoHand640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// Tracking mode with max_hands 1: after the first frame only the crop and the landmark model run.
void BM_Tracking640x480(benchmark::State& state) {
  HandLandmarkerOptions o;
  o.max_hands = 1;
  o.threads = static_cast<int>(state.range(0));
  HandLandmarker tracker(full_models(), o);
  const auto view = frame_with_hand().view();
  tracker.track(view);
  for (auto _ : state) {
    const auto r = tracker.track(view);
    if (r.palm_detector_ran || r.hands.size() != 1) state.SkipWithError("lost the hand");
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  report_memory(state);
}
BENCHMARK(BM_Tracking640x480)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
