// The packed-panel GEMM behind CONV_2D (gemm.hpp): a 6 x 16 register-blocked micro-kernel
// (12 accumulators, two panel vectors and one broadcast: 15 of AVX2's 16 registers), the
// classic shape for 8-wide FMA machines (BLIS's Haswell sgemm kernel uses it too).
#include "learn/tflite/gemm.hpp"

#include <algorithm>
#include <cstring>

#include "learn/tflite/vec8.hpp"

namespace mimic::tflite {
namespace {

constexpr int kMicroRows = 6;
// A tile's rows of `a` (up to 96 x k floats) stay in L2 while its row's panels pass by.
constexpr int kTileRows = 96;
// One panel slice of 256 x 16 floats (16 KB) stays in L1 while the tile's micro-blocks use it.
constexpr int kDepthBlock = 256;

int panel_count(int n) { return (n + kPanel - 1) / kPanel; }

// Where a micro-block's accumulators start and end. `from` has row stride `from_stride` (0:
// every row starts from the same kPanel values, the bias); `to` gets the activated values of its
// first `cols` columns.
struct Ends {
  const float* from;
  int from_stride;
  float* to;
  int to_stride;
  Activation act;
  int cols;
};

// to = act(from + a (R x depth, row stride lda) * b (depth x kPanel)).
template <int R>
void micro_kernel(const float* a, int lda, const float* b, int depth, const Ends& e) {
  Vec8 lo[R], hi[R];
#pragma GCC unroll 6
  for (int r = 0; r < R; ++r) lo[r] = load8(e.from + r * e.from_stride), hi[r] = load8(e.from + r * e.from_stride + 8);
  for (int p = 0; p < depth; ++p, b += kPanel) {
    const Vec8 b0 = load8(b), b1 = load8(b + 8);
#pragma GCC unroll 6
    for (int r = 0; r < R; ++r) {
      const Vec8 x = broadcast8(a[static_cast<std::size_t>(r) * lda + p]);
      lo[r] += x * b0;
      hi[r] += x * b1;
    }
  }
  for (int r = 0; r < R; ++r) {
    float* to = e.to + static_cast<std::size_t>(r) * e.to_stride;
    const Vec8 l = activate8(e.act, lo[r]), h = activate8(e.act, hi[r]);
    if (e.cols == kPanel) {
      store8(to, l), store8(to + 8, h);
    } else if (e.cols == 8) {
      store8(to, l);
    } else {
      float row[kPanel];
      store8(row, l), store8(row + 8, h);
      std::memcpy(to, row, sizeof(float) * e.cols);
    }
  }
}

void micro_block(int rows, const float* a, int lda, const float* b, int depth, const Ends& e) {
  switch (rows) {
    case 6: micro_kernel<6>(a, lda, b, depth, e); break;
    case 5: micro_kernel<5>(a, lda, b, depth, e); break;
    case 4: micro_kernel<4>(a, lda, b, depth, e); break;
    case 3: micro_kernel<3>(a, lda, b, depth, e); break;
    case 2: micro_kernel<2>(a, lda, b, depth, e); break;
    default: micro_kernel<1>(a, lda, b, depth, e); break;
  }
}

// One tile: rows [r0, r0 + rows) x panel `panel`. A depth that fits one block goes from the bias
// straight to y; a deeper one accumulates block by block in a local buffer.
void run_tile(const GemmJob& j, int r0, int rows, int panel) {
  const int col0 = panel * kPanel, cols = std::min(kPanel, j.n - col0);
  float bias[kPanel] = {};
  if (j.bias) std::copy(j.bias + col0, j.bias + col0 + cols, bias);
  alignas(64) float partial[kTileRows * kPanel];
  const float* b = j.panels + static_cast<std::size_t>(panel) * j.k * kPanel;
  float* y = j.y + static_cast<std::size_t>(r0) * j.ldy + col0;
  for (int p0 = 0; p0 < j.k; p0 += kDepthBlock) {
    const int depth = std::min(kDepthBlock, j.k - p0);
    const bool first = p0 == 0, last = p0 + depth == j.k;
    for (int r = 0; r < rows; r += kMicroRows) {
      const Ends e{first ? bias : partial + r * kPanel, first ? 0 : kPanel,
                   last ? y + static_cast<std::size_t>(r) * j.ldy : partial + r * kPanel, last ? j.ldy : kPanel,
                   last ? j.act : Activation::None, last ? cols : kPanel};
      micro_block(std::min(kMicroRows, rows - r), j.a + static_cast<std::size_t>(r0 + r) * j.lda + p0, j.lda,
                  b + static_cast<std::size_t>(p0) * kPanel, depth, e);
    }
  }
}

}  // namespace

std::size_t packed_panels_size(int k, int n) { return static_cast<std::size_t>(panel_count(n)) * k * kPanel; }

std::vector<float> pack_panels(const float* b, int k, int n) {
  std::vector<float> packed(packed_panels_size(k, n), 0.0f);
  for (int p = 0; p < panel_count(n); ++p)
    for (int i = 0; i < k; ++i)
      for (int c = 0; c < kPanel && p * kPanel + c < n; ++c)
        packed[(static_cast<std::size_t>(p) * k + i) * kPanel + c] = b[static_cast<std::size_t>(i) * n + p * kPanel + c];
  return packed;
}

int gemm_tile_count(const GemmJob& job) { return (job.rows + kTileRows - 1) / kTileRows * panel_count(job.n); }

void gemm_tiles(const GemmJob& job, int begin, int end) {
  const int panels = panel_count(job.n);
  // Row-block major: consecutive tiles (one thread's share) reuse the same rows of `a`.
  for (int t = begin; t < end; ++t) {
    const int block = t / panels, panel = t % panels;
    const int r0 = block * kTileRows;
    run_tile(job, r0, std::min(kTileRows, job.rows - r0), panel);
  }
}

}  // namespace mimic::tflite
