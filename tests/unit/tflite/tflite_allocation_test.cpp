// After warm-up, an inference allocates nothing: not the runner, not Eigen's GEMM, not the
// hands pipeline on a tracked frame. Every malloc of the process is counted (glibc: this
// executable's malloc interposes the C library's and forwards to it).
#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <cstdlib>

#include "learn/hands/hand_landmarker.hpp"
#include "learn/imageio/image_file.hpp"
#include "learn/tflite/model.hpp"
#include "tests/support/test_paths.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<long> mallocs{0};
}

extern "C" {
void* malloc(std::size_t n) {
  mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  mallocs.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(alignment, n);
  return *out ? 0 : 12;  // ENOMEM
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
}

namespace mimic {
namespace {

TEST(TfliteAllocation, InferenceAllocatesNothingAfterWarmUp) {
  for (const char* name : {"palm_detection_full.tflite", "hand_landmark_full.tflite", "hand_landmark_lite.tflite"}) {
    for (int threads : {1, 2}) {
      auto model = std::make_shared<const tflite::Model>(tflite::Model::load(test::models_dir() + "/" + name));
      tflite::Session s(model, threads);
      for (float& v : s.input()) v = 0.5f;
      s.run();  // warm-up
      const long before = mallocs.load();
      s.run();
      s.run();
      EXPECT_EQ(mallocs.load() - before, 0) << name << " on " << threads << " thread(s)";
    }
  }
}

TEST(TfliteAllocation, TrackedFrameAllocatesOnlyItsResult) {
  const auto image = hands::read_image(test::testdata_dir() + "/hands/thumbs_up.jpg");
  hands::HandLandmarkerOptions o;
  o.max_hands = 1;
  hands::HandLandmarker tracker(hands::HandModels::load(test::models_dir(), hands::ModelComplexity::full), o);
  tracker.track(image.view());
  tracker.track(image.view());
  const long before = mallocs.load();
  const auto r = tracker.track(image.view());
  ASSERT_EQ(r.hands.size(), 1u);
  ASSERT_FALSE(r.palm_detector_ran);
  // The result's vectors and strings (a handful), never per-op or per-pixel buffers.
  EXPECT_LE(mallocs.load() - before, 8);
}

}  // namespace
}  // namespace mimic
