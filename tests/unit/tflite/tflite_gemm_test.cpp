// The packed-panel GEMM against a plain triple loop, on random shapes that cover every edge of
// its blocking: rows not a multiple of the 6-row micro-block or the 96-row tile, columns not a
// multiple of the 16-wide panel (the 8-wide and odd tails), depths beyond one 256-deep block.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "learn/tflite/gemm.hpp"
#include "learn/tflite/thread_pool.hpp"

namespace mimic::tflite {
namespace {

struct Case {
  int rows, k, n;
  bool bias;
  Activation act;
};

std::vector<float> reference(const std::vector<float>& a, const std::vector<float>& b, const std::vector<float>* bias,
                             const Case& c) {
  std::vector<float> y(static_cast<std::size_t>(c.rows) * c.n);
  for (int r = 0; r < c.rows; ++r)
    for (int j = 0; j < c.n; ++j) {
      double s = bias ? (*bias)[j] : 0.0;
      for (int p = 0; p < c.k; ++p) s += static_cast<double>(a[static_cast<std::size_t>(r) * c.k + p]) * b[static_cast<std::size_t>(p) * c.n + j];
      float v = static_cast<float>(s);
      if (c.act == Activation::Relu) v = std::max(v, 0.0f);
      if (c.act == Activation::Relu6) v = std::clamp(v, 0.0f, 6.0f);
      if (c.act == Activation::ReluN1To1) v = std::clamp(v, -1.0f, 1.0f);
      y[static_cast<std::size_t>(r) * c.n + j] = v;
    }
  return y;
}

void expect_matches_reference(const Case& c, std::mt19937& rng, ParallelFor* pool) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> a(static_cast<std::size_t>(c.rows) * c.k), b(static_cast<std::size_t>(c.k) * c.n), bias(c.n);
  for (auto* v : {&a, &b, &bias})
    for (float& x : *v) x = u(rng);
  const auto packed = pack_panels(b.data(), c.k, c.n);
  ASSERT_EQ(packed.size(), packed_panels_size(c.k, c.n));
  // A guard column each side of y: the kernel must write only its own n columns.
  const int ldy = c.n + 2;
  std::vector<float> y(static_cast<std::size_t>(c.rows) * ldy, 7.0f);
  const GemmJob job{a.data(), c.k, c.rows, c.k, packed.data(), c.n, c.bias ? bias.data() : nullptr, c.act, y.data() + 1, ldy};
  const int tiles = gemm_tile_count(job);
  if (pool)
    pool->run(tiles, [](void* j, int begin, int end, int) { gemm_tiles(*static_cast<const GemmJob*>(j), begin, end); },
              const_cast<GemmJob*>(&job));
  else
    gemm_tiles(job, 0, tiles);
  const auto want = reference(a, b, c.bias ? &bias : nullptr, c);
  for (int r = 0; r < c.rows; ++r) {
    const float* row = y.data() + static_cast<std::size_t>(r) * ldy;
    ASSERT_EQ(row[0], 7.0f) << "row " << r << " written left of its columns";
    ASSERT_EQ(row[c.n + 1], 7.0f) << "row " << r << " written right of its columns";
    for (int j = 0; j < c.n; ++j) {
      const float w = want[static_cast<std::size_t>(r) * c.n + j];
      // float32 accumulation of k terms of magnitude <= 1 against a double reference.
      ASSERT_NEAR(row[j + 1], w, 2e-6f * static_cast<float>(c.k)) << c.rows << "x" << c.k << "x" << c.n << " at " << r << "," << j;
    }
  }
}

TEST(TfliteGemm, MatchesThePlainProductOnRandomShapes) {
  std::mt19937 rng(20261217);
  const Activation acts[] = {Activation::None, Activation::Relu, Activation::Relu6, Activation::ReluN1To1};
  std::uniform_int_distribution<int> rows(1, 220), k(1, 700), n(1, 70), coin(0, 1), act(0, 3);
  for (int i = 0; i < 60; ++i) expect_matches_reference({rows(rng), k(rng), n(rng), coin(rng) == 1, acts[act(rng)]}, rng, nullptr);
}

TEST(TfliteGemm, EdgesOfTheBlocking) {
  std::mt19937 rng(7);
  // Exactly one micro-block, tile, panel and depth block, one past each, and the model's shapes.
  for (const Case& c : {Case{6, 256, 16, true, Activation::None}, Case{7, 257, 17, true, Activation::Relu6},
                        Case{96, 16, 8, false, Activation::None}, Case{97, 27, 24, true, Activation::Relu},
                        Case{49, 1152, 192, true, Activation::None}, Case{1, 1, 1, false, Activation::None},
                        Case{196, 80, 480, true, Activation::None}})
    expect_matches_reference(c, rng, nullptr);
}

TEST(TfliteGemm, TilesSharedByThreadsGiveTheSameProduct) {
  std::mt19937 rng(11);
  ThreadPool pool(2);
  for (const Case& c : {Case{300, 144, 24, true, Activation::None}, Case{49, 600, 40, true, Activation::Relu}})
    expect_matches_reference(c, rng, &pool);
}

}  // namespace
}  // namespace mimic::tflite
