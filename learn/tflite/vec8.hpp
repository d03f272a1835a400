#pragma once
// Eight floats in one vector register (GCC/Clang vector extension: one AVX register with
// -march=native, a pair of SSE registers otherwise), shared by the convolution kernels. Loads and
// stores go through memcpy: NHWC rows and packed panels need not be aligned.
#include <cstring>

#include "learn/tflite/model_file.hpp"

namespace mimic::tflite {

using Vec8 = float __attribute__((vector_size(32)));

inline Vec8 load8(const float* p) {
  Vec8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store8(float* p, Vec8 v) { std::memcpy(p, &v, sizeof v); }
// Not `Vec8{} + x`: that is a real addition (of +0.0, which changes -0.0), one more uop per use.
inline Vec8 broadcast8(float x) { return Vec8{x, x, x, x, x, x, x, x}; }

inline Vec8 activate8(Activation act, Vec8 v) {
  const Vec8 zero = {}, six = zero + 6.0f, one = zero + 1.0f;
  switch (act) {
    case Activation::Relu: return v > zero ? v : zero;
    case Activation::Relu6: v = v > zero ? v : zero; return v < six ? v : six;
    case Activation::ReluN1To1: v = v > -one ? v : -one; return v < one ? v : one;
    default: return v;
  }
}

}  // namespace mimic::tflite
