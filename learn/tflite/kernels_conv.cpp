// Convolutions: CONV_2D as one GEMM per call (gemm.hpp; im2col only for k > 1 or stride > 1),
// DEPTHWISE_CONV_2D as a direct loop over channel vectors (NHWC keeps channels contiguous).
#include <Eigen/Core>
#include <algorithm>
#include <cstring>

#include "learn/tflite/gemm.hpp"
#include "learn/tflite/kernels.hpp"
#include "learn/tflite/vec8.hpp"

namespace mimic::tflite {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRowMap = Eigen::Map<const RowMatrix>;

bool is_pointwise(int kh, int kw, int stride_h, int stride_w) { return kh == 1 && kw == 1 && stride_h == 1 && stride_w == 1; }

// Rows [begin, end) of the im2col matrix: one row per output pixel, kh*kw*cin columns in the
// filter's (ky, kx, c) order; taps in the padding are zero.
void im2col_rows(const float* in, Hwc in_shape, int kh, int kw, int stride_h, int stride_w, Pad2D pad, Hwc out_shape,
                 int begin, int end, float* cols) {
  const std::size_t row_len = static_cast<std::size_t>(kh) * kw * in_shape.c;
  for (int r = begin; r < end; ++r) {
    const int oy = r / out_shape.w, ox = r % out_shape.w;
    float* dst = cols + static_cast<std::size_t>(r) * row_len;
    for (int ky = 0; ky < kh; ++ky) {
      const int iy = oy * stride_h - pad.top + ky;
      for (int kx = 0; kx < kw; ++kx, dst += in_shape.c) {
        const int ix = ox * stride_w - pad.left + kx;
        if (iy < 0 || iy >= in_shape.h || ix < 0 || ix >= in_shape.w) {
          std::fill(dst, dst + in_shape.c, 0.0f);
        } else {
          std::memcpy(dst, in + (static_cast<std::size_t>(iy) * in_shape.w + ix) * in_shape.c, sizeof(float) * in_shape.c);
        }
      }
    }
  }
}

// One windowed op's operands, handed to the row workers.
struct ConvJob {
  const float* in;
  Hwc in_shape;
  const float* weights;
  const float* bias;
  int kh, kw, stride_h, stride_w;
  Pad2D pad;
  Activation act;
  float* out;
  Hwc out_shape;
  float* scratch = nullptr;
};

void im2col_body(void* ctx, int begin, int end, int /*worker*/) {
  const auto& j = *static_cast<const ConvJob*>(ctx);
  im2col_rows(j.in, j.in_shape, j.kh, j.kw, j.stride_h, j.stride_w, j.pad, j.out_shape, begin, end, j.scratch);
}

void gemm_body(void* ctx, int begin, int end, int /*worker*/) { gemm_tiles(*static_cast<const GemmJob*>(ctx), begin, end); }

// One output pixel, any position (borders clip the window).
void depthwise_pixel(const ConvJob& j, int oy, int ox) {
  const int c = j.in_shape.c;
  const int iy0 = oy * j.stride_h - j.pad.top, ix0 = ox * j.stride_w - j.pad.left;
  const int ky_lo = std::max(0, -iy0), ky_hi = std::min(j.kh, j.in_shape.h - iy0);
  const int kx_lo = std::max(0, -ix0), kx_hi = std::min(j.kw, j.in_shape.w - ix0);
  float* o = j.out + (static_cast<std::size_t>(oy) * j.out_shape.w + ox) * c;
  int ch = 0;
  // 32 channels at a time: four independent accumulators, as in depthwise_quad.
  for (; ch + 32 <= c; ch += 32) {
    Vec8 a[4];
    for (int v = 0; v < 4; ++v) a[v] = j.bias ? load8(j.bias + ch + 8 * v) : Vec8{};
    for (int ky = ky_lo; ky < ky_hi; ++ky) {
      // From the window's first column inside the image: a pointer to the padding left of it
      // would point before the buffer (undefined, even unread).
      const float* x = j.in + (static_cast<std::size_t>(iy0 + ky) * j.in_shape.w + (ix0 + kx_lo)) * c + ch;
      const float* w = j.weights + (static_cast<std::size_t>(ky) * j.kw + kx_lo) * c + ch;
      for (int kx = 0; kx < kx_hi - kx_lo; ++kx) {
        const std::size_t at = static_cast<std::size_t>(kx) * c;
        for (int v = 0; v < 4; ++v) a[v] += load8(x + at + 8 * v) * load8(w + at + 8 * v);
      }
    }
    for (int v = 0; v < 4; ++v) store8(o + ch + 8 * v, activate8(j.act, a[v]));
  }
  for (; ch + 8 <= c; ch += 8) {
    Vec8 acc = j.bias ? load8(j.bias + ch) : Vec8{};
    for (int ky = ky_lo; ky < ky_hi; ++ky) {
      const float* x = j.in + (static_cast<std::size_t>(iy0 + ky) * j.in_shape.w + (ix0 + kx_lo)) * c + ch;
      const float* w = j.weights + (static_cast<std::size_t>(ky) * j.kw + kx_lo) * c + ch;
      for (int kx = 0; kx < kx_hi - kx_lo; ++kx) acc += load8(x + static_cast<std::size_t>(kx) * c) * load8(w + static_cast<std::size_t>(kx) * c);
    }
    store8(o + ch, activate8(j.act, acc));
  }
  for (; ch < c; ++ch) {
    float acc = j.bias ? j.bias[ch] : 0.0f;
    for (int ky = ky_lo; ky < ky_hi; ++ky)
      for (int kx = kx_lo; kx < kx_hi; ++kx)
        acc += j.in[(static_cast<std::size_t>(iy0 + ky) * j.in_shape.w + ix0 + kx) * c + ch] *
               j.weights[(static_cast<std::size_t>(ky) * j.kw + kx) * c + ch];
    o[ch] = acc;
    apply_activation(j.act, &o[ch], 1);
  }
}

// Four horizontally adjacent output pixels whose windows lie inside the row: four independent
// accumulators hide the FMA latency, and each weight vector is loaded once for all four.
void depthwise_quad(const ConvJob& j, int oy, int ox) {
  const int c = j.in_shape.c, sw = j.stride_w;
  const int iy0 = oy * j.stride_h - j.pad.top, ix0 = ox * sw - j.pad.left;
  const int ky_lo = std::max(0, -iy0), ky_hi = std::min(j.kh, j.in_shape.h - iy0);
  float* o = j.out + (static_cast<std::size_t>(oy) * j.out_shape.w + ox) * c;
  const std::size_t step = static_cast<std::size_t>(sw) * c;  // next output pixel's window
  int ch = 0;
  for (; ch + 8 <= c; ch += 8) {
    const Vec8 b = j.bias ? load8(j.bias + ch) : Vec8{};
    Vec8 a0 = b, a1 = b, a2 = b, a3 = b;
    for (int ky = ky_lo; ky < ky_hi; ++ky) {
      const float* x = j.in + (static_cast<std::size_t>(iy0 + ky) * j.in_shape.w + ix0) * c + ch;
      const float* w = j.weights + static_cast<std::size_t>(ky) * j.kw * c + ch;
      for (int kx = 0; kx < j.kw; ++kx) {
        const Vec8 wv = load8(w + static_cast<std::size_t>(kx) * c);
        const float* xk = x + static_cast<std::size_t>(kx) * c;
        a0 += load8(xk) * wv;
        a1 += load8(xk + step) * wv;
        a2 += load8(xk + 2 * step) * wv;
        a3 += load8(xk + 3 * step) * wv;
      }
    }
    store8(o + ch, activate8(j.act, a0));
    store8(o + c + ch, activate8(j.act, a1));
    store8(o + 2 * c + ch, activate8(j.act, a2));
    store8(o + 3 * c + ch, activate8(j.act, a3));
  }
  if (ch < c)
    for (int k = 0; k < 4; ++k) {
      // The channel tail, pixel by pixel (never taken by the MediaPipe models: C % 8 == 0).
      const int iy = iy0, ix = ix0 + k * sw;
      float* ok = o + static_cast<std::size_t>(k) * c;
      for (int cc = ch; cc < c; ++cc) {
        float acc = j.bias ? j.bias[cc] : 0.0f;
        for (int ky = ky_lo; ky < ky_hi; ++ky)
          for (int kx = 0; kx < j.kw; ++kx)
            acc += j.in[(static_cast<std::size_t>(iy + ky) * j.in_shape.w + ix + kx) * c + cc] *
                   j.weights[(static_cast<std::size_t>(ky) * j.kw + kx) * c + cc];
        ok[cc] = acc;
        apply_activation(j.act, &ok[cc], 1);
      }
    }
}

void depthwise_rows(void* ctx, int begin, int end, int /*worker*/) {
  const auto& j = *static_cast<const ConvJob*>(ctx);
  // Output columns whose window needs no clipping: ix0 >= 0 and ix0 + kw <= W.
  const int first = (j.pad.left + j.stride_w - 1) / j.stride_w;
  const int last = j.in_shape.w - j.kw + j.pad.left >= 0 ? (j.in_shape.w - j.kw + j.pad.left) / j.stride_w + 1 : 0;
  const int inner_begin = std::min(first, j.out_shape.w), inner_end = std::max(inner_begin, std::min(last, j.out_shape.w));
  for (int oy = begin; oy < end; ++oy) {
    int ox = 0;
    for (; ox < inner_begin; ++ox) depthwise_pixel(j, oy, ox);
    for (; ox + 4 <= inner_end; ox += 4) depthwise_quad(j, oy, ox);
    for (; ox < j.out_shape.w; ++ox) depthwise_pixel(j, oy, ox);
  }
}

}  // namespace

std::vector<float> prepare_conv_weights(const float* ohwi, int cout, int kh, int kw, int cin) {
  const std::size_t k = static_cast<std::size_t>(kh) * kw * cin;
  std::vector<float> ko(k * cout);
  for (int o = 0; o < cout; ++o)
    for (std::size_t i = 0; i < k; ++i) ko[i * cout + o] = ohwi[o * k + i];
  return pack_panels(ko.data(), static_cast<int>(k), cout);
}

std::size_t conv_scratch_size(Hwc in, Hwc out, int kh, int kw, int stride_h, int stride_w) {
  if (is_pointwise(kh, kw, stride_h, stride_w)) return 0;
  return static_cast<std::size_t>(out.h) * out.w * kh * kw * in.c;
}

void conv2d(const float* in, Hwc in_shape, const float* weights, const float* bias, int kh, int kw, int stride_h,
            int stride_w, Pad2D pad, Activation act, float* out, Hwc out_shape, float* scratch, ParallelFor* parallel) {
  const int rows = out_shape.h * out_shape.w, k = kh * kw * in_shape.c;
  // Below ~2 M multiply-adds, waking a worker costs more than it saves.
  const bool threaded = parallel && parallel->workers() > 1 && static_cast<double>(rows) * k * out_shape.c >= 2e6;
  const float* a = in;
  if (!is_pointwise(kh, kw, stride_h, stride_w)) {
    ConvJob job{in, in_shape, nullptr, nullptr, kh, kw, stride_h, stride_w, pad, act, out, out_shape, scratch};
    if (threaded) parallel->run(rows, im2col_body, &job);
    else im2col_body(&job, 0, rows, 0);
    a = scratch;
  }
  GemmJob gemm{a, k, rows, k, weights, out_shape.c, bias, act, out, out_shape.c};
  const int tiles = gemm_tile_count(gemm);
  if (threaded) parallel->run(tiles, gemm_body, &gemm);
  else gemm_tiles(gemm, 0, tiles);
}

void depthwise_conv2d(const float* in, Hwc in_shape, const float* weights_hwc, const float* bias, int kh, int kw,
                      int stride_h, int stride_w, Pad2D pad, Activation act, float* out, Hwc out_shape,
                      ParallelFor* parallel) {
  ConvJob job{in, in_shape, weights_hwc, bias, kh, kw, stride_h, stride_w, pad, act, out, out_shape};
  const double macs = static_cast<double>(out_shape.size()) * kh * kw;
  if (parallel && parallel->workers() > 1 && out_shape.h >= 8 && macs >= 1e6) parallel->run(out_shape.h, depthwise_rows, &job);
  else depthwise_rows(&job, 0, out_shape.h, 0);
}

void fully_connected(const float* in, int cin, const float* weights_oi, const float* bias, int cout, Activation act,
                     float* out) {
  Eigen::Map<Eigen::VectorXf> y(out, cout);
  y.noalias() = ConstRowMap(weights_oi, cout, cin) * Eigen::Map<const Eigen::VectorXf>(in, cin);
  if (bias) y += Eigen::Map<const Eigen::VectorXf>(bias, cout);
  apply_activation(act, out, static_cast<std::size_t>(cout));
}

}  // namespace mimic::tflite
