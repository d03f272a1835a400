// Each kernel of the model runner on small cases computed by hand (TFLite reference semantics).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "learn/tflite/half.hpp"
#include "learn/tflite/kernels.hpp"
#include "learn/tflite/memory_plan.hpp"
#include "learn/tflite/thread_pool.hpp"

namespace mimic::tflite {
namespace {

TEST(TfliteWindow, SamePaddingIsAsymmetricOnStrideTwo) {
  // 5x5 stride 2 on an even size: (1, 2); 3x3 stride 2: (0, 1); odd sizes pad symmetrically.
  auto w = window_1d(Padding::Same, 192, 5, 2);
  EXPECT_EQ(w.out, 96);
  EXPECT_EQ(w.before, 1);
  EXPECT_EQ(w.after, 2);
  w = window_1d(Padding::Same, 224, 3, 2);
  EXPECT_EQ(w.out, 112);
  EXPECT_EQ(w.before, 0);
  EXPECT_EQ(w.after, 1);
  w = window_1d(Padding::Same, 7, 3, 1);
  EXPECT_EQ(w.out, 7);
  EXPECT_EQ(w.before, 1);
  EXPECT_EQ(w.after, 1);
  w = window_1d(Padding::Valid, 112, 2, 2);
  EXPECT_EQ(w.out, 56);
  EXPECT_EQ(w.before + w.after, 0);
}

TEST(TfliteConv, ThreeByThreeStrideTwoSameWithBiasAndRelu6) {
  // 4x4x1 input 1..16, filter of ones (1 output channel), stride 2, SAME: pads (0,1) per axis.
  std::vector<float> in(16);
  for (int i = 0; i < 16; ++i) in[i] = static_cast<float>(i + 1);
  const std::vector<float> ohwi(9, 1.0f);
  const auto w = prepare_conv_weights(ohwi.data(), 1, 3, 3, 1);
  const float bias = -60.0f;
  Hwc is{4, 4, 1}, os{2, 2, 1};
  std::vector<float> out(4), scratch(conv_scratch_size(is, os, 3, 3, 2, 2));
  const auto wy = window_1d(Padding::Same, 4, 3, 2);
  conv2d(in.data(), is, w.data(), &bias, 3, 3, 2, 2, {wy.before, wy.before, wy.after, wy.after}, Activation::Relu6,
         out.data(), os, scratch.data());
  // Windows: rows 0-2 x cols 0-2 = 54; rows 0-2 x cols 2-3 = 3+4+7+8+11+12 = 45;
  // rows 2-3 x cols 0-2 = 9+10+11+13+14+15 = 72; rows 2-3 x cols 2-3 = 11+12+15+16 = 54.
  EXPECT_FLOAT_EQ(out[0], 0.0f);  // 54 - 60 -> relu6 0
  EXPECT_FLOAT_EQ(out[1], 0.0f);
  EXPECT_FLOAT_EQ(out[2], 6.0f);  // 72 - 60 = 12 -> 6
  EXPECT_FLOAT_EQ(out[3], 0.0f);
  conv2d(in.data(), is, w.data(), nullptr, 3, 3, 2, 2, {0, 0, 1, 1}, Activation::None, out.data(), os, scratch.data());
  EXPECT_FLOAT_EQ(out[0], 54.0f);
  EXPECT_FLOAT_EQ(out[1], 45.0f);
  EXPECT_FLOAT_EQ(out[2], 72.0f);
  EXPECT_FLOAT_EQ(out[3], 54.0f);
}

TEST(TfliteConv, PointwiseMixesChannelsInOhwiOrder) {
  // 1x2 pixels, 2 channels in, 3 out. Filter [O=3][1][1][I=2].
  const std::vector<float> in = {1, 2, 3, 4};
  const std::vector<float> ohwi = {1, 0, 0, 1, 1, 1};
  const auto w = prepare_conv_weights(ohwi.data(), 3, 1, 1, 2);
  const std::vector<float> bias = {0.5f, 0, -1};
  std::vector<float> out(6);
  conv2d(in.data(), {1, 2, 2}, w.data(), bias.data(), 1, 1, 1, 1, {}, Activation::None, out.data(), {1, 2, 3},
         nullptr);
  EXPECT_EQ(out, (std::vector<float>{1.5f, 2, 2, 3.5f, 4, 6}));
}

TEST(TfliteConv, ThreadedConvMatchesSingleThreaded) {
  // Large enough (2.4 M and 1.2 M multiply-adds) for the kernels to split the work.
  Hwc is{64, 64, 8}, os{32, 32, 32};
  std::vector<float> in(is.size()), ohwi(32 * 3 * 3 * 8), bias(32);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = std::sin(0.1f * static_cast<float>(i));
  for (std::size_t i = 0; i < ohwi.size(); ++i) ohwi[i] = std::cos(0.07f * static_cast<float>(i));
  for (std::size_t i = 0; i < bias.size(); ++i) bias[i] = 0.1f * static_cast<float>(i);
  const auto w = prepare_conv_weights(ohwi.data(), 32, 3, 3, 8);
  std::vector<float> a(os.size()), b(os.size()), scratch(conv_scratch_size(is, os, 3, 3, 2, 2));
  conv2d(in.data(), is, w.data(), bias.data(), 3, 3, 2, 2, {0, 0, 1, 1}, Activation::Relu, a.data(), os, scratch.data());
  ThreadPool pool(2);
  conv2d(in.data(), is, w.data(), bias.data(), 3, 3, 2, 2, {0, 0, 1, 1}, Activation::Relu, b.data(), os, scratch.data(),
         &pool);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-5f * (1 + std::abs(a[i])));
  const Hwc ds{64, 64, 32};
  std::vector<float> din(ds.size()), dw(9 * 32, 0.25f), c(ds.size()), d(ds.size());
  for (std::size_t i = 0; i < din.size(); ++i) din[i] = std::sin(0.01f * static_cast<float>(i));
  depthwise_conv2d(din.data(), ds, dw.data(), nullptr, 3, 3, 1, 1, {1, 1, 1, 1}, Activation::None, c.data(), ds);
  depthwise_conv2d(din.data(), ds, dw.data(), nullptr, 3, 3, 1, 1, {1, 1, 1, 1}, Activation::None, d.data(), ds, &pool);
  EXPECT_EQ(c, d);
}

TEST(TfliteDepthwise, FiveByFiveSameSumsTheWindowPerChannel) {
  // 3x3x2: channel 0 all ones, channel 1 all twos; weights 1 for ch 0 and -1 for ch 1, bias (1, 0).
  std::vector<float> in(18);
  for (int p = 0; p < 9; ++p) in[2 * p] = 1, in[2 * p + 1] = 2;
  std::vector<float> w(25 * 2);
  for (int t = 0; t < 25; ++t) w[2 * t] = 1, w[2 * t + 1] = -1;
  const std::vector<float> bias = {1, 0};
  std::vector<float> out(18);
  depthwise_conv2d(in.data(), {3, 3, 2}, w.data(), bias.data(), 5, 5, 1, 1, {2, 2, 2, 2}, Activation::None, out.data(),
                   {3, 3, 2});
  // Every 5x5 window centred in a 3x3 image covers all 9 pixels.
  for (int p = 0; p < 9; ++p) {
    EXPECT_FLOAT_EQ(out[2 * p], 10.0f);
    EXPECT_FLOAT_EQ(out[2 * p + 1], -18.0f);
  }
  // Stride 2 on 4x4 SAME (pads 1 before, 2 after): output 0 covers input rows 0-3, output 1 rows 1-3.
  std::vector<float> in4(16, 1.0f), w1(25, 1.0f), out4(4);
  depthwise_conv2d(in4.data(), {4, 4, 1}, w1.data(), nullptr, 5, 5, 2, 2, {1, 1, 2, 2}, Activation::Relu6, out4.data(),
                   {2, 2, 1});
  EXPECT_FLOAT_EQ(out4[0], 6.0f);  // 16 -> relu6
  std::vector<float> out4n(4);
  depthwise_conv2d(in4.data(), {4, 4, 1}, w1.data(), nullptr, 5, 5, 2, 2, {1, 1, 2, 2}, Activation::None, out4n.data(),
                   {2, 2, 1});
  EXPECT_EQ(out4n, (std::vector<float>{16, 12, 12, 9}));
}

// The textbook loop, to hold the blocked kernel to on random shapes.
std::vector<float> naive_depthwise(const std::vector<float>& in, Hwc is, const std::vector<float>& w, const float* bias,
                                   int k, int stride, Pad2D pad, Hwc os) {
  std::vector<float> out(os.size());
  for (int oy = 0; oy < os.h; ++oy)
    for (int ox = 0; ox < os.w; ++ox)
      for (int c = 0; c < is.c; ++c) {
        double acc = bias ? bias[c] : 0.0;
        for (int ky = 0; ky < k; ++ky)
          for (int kx = 0; kx < k; ++kx) {
            const int iy = oy * stride - pad.top + ky, ix = ox * stride - pad.left + kx;
            if (iy >= 0 && iy < is.h && ix >= 0 && ix < is.w) acc += in[(iy * is.w + ix) * is.c + c] * w[(ky * k + kx) * is.c + c];
          }
        out[(oy * os.w + ox) * is.c + c] = static_cast<float>(acc);
      }
  return out;
}

TEST(TfliteDepthwise, BlockedKernelMatchesTheTextbookLoopOnRandomShapes) {
  unsigned seed = 42;
  const auto uniform = [&] { return seed = seed * 1664525u + 1013904223u, static_cast<float>(seed >> 8) / 16777216.0f - 0.5f; };
  for (int round = 0; round < 40; ++round) {
    const int k = round % 2 ? 5 : 3, stride = 1 + (round / 2) % 2;
    const Hwc is{3 + static_cast<int>(seed % 17), 3 + static_cast<int>((seed >> 5) % 23), 1 + static_cast<int>((seed >> 10) % 37)};
    const auto wy = window_1d(Padding::Same, is.h, k, stride), wx = window_1d(Padding::Same, is.w, k, stride);
    const Hwc os{wy.out, wx.out, is.c};
    std::vector<float> in(is.size()), w(static_cast<std::size_t>(k) * k * is.c), bias(is.c);
    for (auto& v : in) v = uniform();
    for (auto& v : w) v = uniform();
    for (auto& v : bias) v = uniform();
    std::vector<float> out(os.size());
    const Pad2D pad{wy.before, wx.before, wy.after, wx.after};
    depthwise_conv2d(in.data(), is, w.data(), bias.data(), k, k, stride, stride, pad, Activation::None, out.data(), os);
    const auto want = naive_depthwise(in, is, w, bias.data(), k, stride, pad, os);
    for (std::size_t i = 0; i < out.size(); ++i) ASSERT_NEAR(out[i], want[i], 1e-5) << "round " << round << " at " << i;
  }
}

TEST(TfliteBasic, AddPreluLogisticFullyConnected) {
  const std::vector<float> a = {1, -2, 3, -4}, b = {1, 1, 1, 1};
  std::vector<float> y(4);
  add(a.data(), b.data(), 4, Activation::Relu, y.data());
  EXPECT_EQ(y, (std::vector<float>{2, 0, 4, 0}));
  const std::vector<float> alpha = {0.5f, 0.25f};
  prelu(a.data(), alpha.data(), 2, 2, y.data());
  EXPECT_EQ(y, (std::vector<float>{1, -0.5f, 3, -1}));
  const std::vector<float> x = {0, 2};
  logistic(x.data(), 2, y.data());
  EXPECT_FLOAT_EQ(y[0], 0.5f);
  EXPECT_FLOAT_EQ(y[1], 1.0f / (1.0f + std::exp(-2.0f)));
  const std::vector<float> w = {1, 2, 3, 4, 5, 6}, bias = {0.5f, -0.5f};  // [2 out][3 in]
  const std::vector<float> v = {1, 1, 2};
  fully_connected(v.data(), 3, w.data(), bias.data(), 2, Activation::None, y.data());
  EXPECT_FLOAT_EQ(y[0], 9.5f);
  EXPECT_FLOAT_EQ(y[1], 20.5f);
}

TEST(TfliteBasic, MaxPoolPadMeanConcatenate) {
  std::vector<float> in(16);
  for (int i = 0; i < 16; ++i) in[i] = static_cast<float>(i);
  std::vector<float> out(4);
  max_pool2d(in.data(), {4, 4, 1}, 2, 2, 2, 2, {}, Activation::None, out.data(), {2, 2, 1});
  EXPECT_EQ(out, (std::vector<float>{5, 7, 13, 15}));

  const std::vector<float> px = {1, 2};  // 1x1x2 -> 1x1x4, two zero channels after
  std::vector<float> padded(4, -1);
  const int before[4] = {0, 0, 0, 0}, after[4] = {0, 0, 0, 2};
  pad(px.data(), {1, 1, 2}, before, after, padded.data(), {1, 1, 4});
  EXPECT_EQ(padded, (std::vector<float>{1, 2, 0, 0}));

  std::vector<float> m(1);
  mean_hw(in.data(), {4, 4, 1}, m.data());
  EXPECT_FLOAT_EQ(m[0], 7.5f);

  const std::vector<float> p = {1, 2, 3, 4}, q = {9, 8};  // [2][2] ++ [2][1] along axis 1
  const float* inputs[] = {p.data(), q.data()};
  const std::size_t inner[] = {2, 1};
  std::vector<float> cat(6);
  concatenate(inputs, inner, 2, 2, cat.data());
  EXPECT_EQ(cat, (std::vector<float>{1, 2, 9, 3, 4, 8}));
}

TEST(TfliteBasic, ResizeBilinearHalfPixelCentres) {
  // 2x2 -> 4x4 with half-pixel centres: source coords -0.25, 0.25, 0.75, 1.25 (clamped).
  const std::vector<float> in = {0, 4, 8, 12};
  std::vector<float> out(16);
  resize_bilinear(in.data(), {2, 2, 1}, false, true, out.data(), {4, 4, 1});
  // Row 0 (y = -0.25 -> lo = hi = 0 blend equal rows): x weights give 0, 1, 3, 4.
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[1], 1.0f);
  EXPECT_FLOAT_EQ(out[2], 3.0f);
  EXPECT_FLOAT_EQ(out[3], 4.0f);
  // Row 1 (y = 0.25): a quarter of the way to the second row (+2).
  EXPECT_FLOAT_EQ(out[4], 2.0f);
  EXPECT_FLOAT_EQ(out[7], 6.0f);
  EXPECT_FLOAT_EQ(out[15], 12.0f);
  // align_corners maps the corners onto each other.
  resize_bilinear(in.data(), {2, 2, 1}, true, false, out.data(), {4, 4, 1});
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[3], 4.0f);
  EXPECT_FLOAT_EQ(out[1], 4.0f / 3.0f);
}

TEST(TfliteHalf, ConvertsEveryClassOfValue) {
  EXPECT_EQ(half_to_float(0x3c00), 1.0f);
  EXPECT_EQ(half_to_float(0xc000), -2.0f);
  EXPECT_EQ(half_to_float(0x7bff), 65504.0f);
  EXPECT_EQ(half_to_float(0x0001), std::ldexp(1.0f, -24));  // smallest subnormal
  EXPECT_EQ(half_to_float(0x03ff), std::ldexp(1023.0f, -24));
  EXPECT_EQ(half_to_float(0x3555), 0.333251953125f);
  EXPECT_TRUE(std::signbit(half_to_float(0x8000)));
  EXPECT_TRUE(std::isinf(half_to_float(0x7c00)));
  EXPECT_TRUE(std::isnan(half_to_float(0x7e00)));
}

TEST(TfliteMemoryPlan, OverlappingLifetimesNeverShareBytes) {
  // A chain a -> b -> c -> d: a and c can share, b and d can share.
  const std::vector<Lifetime> chain = {{100, -1, 0}, {100, 0, 1}, {100, 1, 2}, {100, 2, 3}};
  const auto plan = plan_memory(chain, 1);
  EXPECT_EQ(plan.total, 200u);
  // Randomized: any two tensors alive at the same step occupy disjoint ranges.
  unsigned seed = 7;
  const auto next = [&] { return seed = seed * 1103515245u + 12345u, (seed >> 8) % 1000u; };
  for (int round = 0; round < 50; ++round) {
    std::vector<Lifetime> ts;
    for (int i = 0; i < 30; ++i) {
      const int first = static_cast<int>(next() % 40);
      ts.push_back({1 + next(), first, first + static_cast<int>(next() % 10)});
    }
    const auto p = plan_memory(ts, 16);
    for (std::size_t i = 0; i < ts.size(); ++i) {
      EXPECT_LE(p.offsets[i] + ts[i].size, p.total);
      for (std::size_t j = i + 1; j < ts.size(); ++j) {
        if (ts[i].first > ts[j].last || ts[j].first > ts[i].last) continue;
        const bool disjoint = p.offsets[i] + ts[i].size <= p.offsets[j] || p.offsets[j] + ts[j].size <= p.offsets[i];
        EXPECT_TRUE(disjoint) << i << " " << j;
      }
    }
  }
}

}  // namespace
}  // namespace mimic::tflite
