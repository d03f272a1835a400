#pragma once
// The convolutions' matrix product, y = act(a * b + bias), with b (the filter) packed once at
// load time. Tuned for the shapes of the MediaPipe models (k <= ~1200, n <= ~1200, rows from 49
// to 12544): Eigen's general product re-packed the constant filter on every call (10 % of an
// inference) and reached a third of the CPU's peak on these sizes.
//
// Layout: b (k x n) is cut into panels of kPanel columns, each stored k x kPanel row by row
// (the last zero-padded), so a micro-kernel streams one panel contiguously while it broadcasts
// a's values. Work is cut into tiles (a block of rows x one panel) that threads share.
#include <cstddef>
#include <vector>

#include "learn/tflite/model_file.hpp"

namespace mimic::tflite {

inline constexpr int kPanel = 16;

std::size_t packed_panels_size(int k, int n);
// `b` is k x n row-major.
std::vector<float> pack_panels(const float* b, int k, int n);

struct GemmJob {
  const float* a = nullptr;  // rows x k, row stride lda
  int lda = 0, rows = 0, k = 0;
  const float* panels = nullptr;  // pack_panels(b, k, n)
  int n = 0;
  const float* bias = nullptr;  // n values or null
  Activation act = Activation::None;
  float* y = nullptr;  // rows x n, row stride ldy
  int ldy = 0;
};

int gemm_tile_count(const GemmJob& job);
// Computes tiles [begin, end) of the product; tiles are disjoint in y.
void gemm_tiles(const GemmJob& job, int begin, int end);

}  // namespace mimic::tflite
