#pragma once
// The float32 kernels of the runner, on NHWC tensors with batch 1, as plain functions over
// pointers so that each can be tested on small hand-computed cases. Semantics follow TensorFlow
// Lite's reference kernels (tensorflow/lite/kernels/internal/reference/*.h).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "learn/tflite/model_file.hpp"

namespace mimic::tflite {

struct Hwc {  // one image of a batch-1 NHWC tensor
  int h = 1, w = 1, c = 1;
  std::size_t size() const { return static_cast<std::size_t>(h) * w * c; }
  // A 4-D NHWC shape's image; any other shape as one pixel of `elements` channels.
  static Hwc of(const std::vector<int>& shape, std::size_t elements) {
    if (shape.size() == 4) return {shape[1], shape[2], shape[3]};
    return {1, 1, static_cast<int>(elements)};
  }
};

struct Pad2D {
  int top = 0, left = 0, bottom = 0, right = 0;
};

// TF "SAME": out = ceil(in / s), the total padding split with the extra pixel after (bottom/right).
// "VALID": out = (in - k) / s + 1, no padding.
struct Window1D {
  int out = 0, before = 0, after = 0;
};
Window1D window_1d(Padding padding, int in, int kernel, int stride);

// Splits [0, n) into parts; the runner passes one that runs them on worker threads.
class ParallelFor {
 public:
  virtual ~ParallelFor() = default;
  virtual int workers() const = 0;
  // Calls body(ctx, begin, end, worker) on disjoint ranges covering [0, n), worker in
  // [0, workers()) (0 is the calling thread), and returns when all are done.
  virtual void run(int n, void (*body)(void* ctx, int begin, int end, int worker), void* ctx) = 0;
};

void apply_activation(Activation act, float* data, std::size_t n);

// CONV_2D. `weights` is the filter prepared for the GEMM (prepare_conv_weights: the
// (kh*kw*cin) x cout matrix in gemm.hpp's panels); `scratch` holds out.h*out.w*kh*kw*cin floats
// unless the conv is 1x1 with stride 1 and no padding (conv_scratch_size).
std::vector<float> prepare_conv_weights(const float* ohwi, int cout, int kh, int kw, int cin);
std::size_t conv_scratch_size(Hwc in, Hwc out, int kh, int kw, int stride_h, int stride_w);
void conv2d(const float* in, Hwc in_shape, const float* weights, const float* bias, int kh, int kw, int stride_h,
            int stride_w, Pad2D pad, Activation act, float* out, Hwc out_shape, float* scratch,
            ParallelFor* parallel = nullptr);

// DEPTHWISE_CONV_2D with depth multiplier 1; weights in TFLite's [1, kh, kw, c] layout.
void depthwise_conv2d(const float* in, Hwc in_shape, const float* weights_hwc, const float* bias, int kh, int kw,
                      int stride_h, int stride_w, Pad2D pad, Activation act, float* out, Hwc out_shape,
                      ParallelFor* parallel = nullptr);

// FULLY_CONNECTED: out[o] = sum_i in[i] * weights[o][i] + bias[o]  (weights [cout, cin]).
void fully_connected(const float* in, int cin, const float* weights_oi, const float* bias, int cout, Activation act,
                     float* out);

void add(const float* a, const float* b, std::size_t n, Activation act, float* out);
// PRELU with alpha broadcast over the channel axis (alpha shape [1, 1, C] or [C]).
void prelu(const float* in, const float* alpha, std::size_t pixels, int channels, float* out);
void logistic(const float* in, std::size_t n, float* out);
void max_pool2d(const float* in, Hwc in_shape, int fh, int fw, int stride_h, int stride_w, Pad2D pad, Activation act,
                float* out, Hwc out_shape);
// PAD with zeros; `before`/`after` per NHWC axis (the batch axis must be 0).
void pad(const float* in, Hwc in_shape, const int before[4], const int after[4], float* out, Hwc out_shape);
void resize_bilinear(const float* in, Hwc in_shape, bool align_corners, bool half_pixel_centers, float* out,
                     Hwc out_shape);
// MEAN over the spatial axes (1, 2): [1, h, w, c] -> [c].
void mean_hw(const float* in, Hwc in_shape, float* out);
// CONCATENATION of row-major tensors along one axis: each input is outer x inner_i.
void concatenate(const float* const* inputs, const std::size_t* inner_sizes, std::size_t count, std::size_t outer,
                 float* out);

}  // namespace mimic::tflite
