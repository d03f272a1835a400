// Session: runs a compiled Model's steps over its own arena.
#include <algorithm>
#include <stdexcept>

#include "learn/tflite/model.hpp"
#include "learn/tflite/thread_pool.hpp"

namespace mimic::tflite {

Session::Session(std::shared_ptr<const Model> model, int threads)
    : model_(std::move(model)), arena_(model_->arena_floats_), scratch_(model_->scratch_floats_) {
  if (threads > 1) parallel_ = std::make_unique<ThreadPool>(threads);
}
Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

std::span<float> Session::input(std::size_t i) {
  const auto& s = model_->slots_[model_->input_slots_.at(i)];
  return {arena_.data() + s.offset, s.elements};
}

std::span<const float> Session::output(std::size_t i) const {
  const auto& s = model_->slots_[model_->output_slots_.at(i)];
  return {arena_.data() + s.offset, s.elements};
}

const float* Session::read(int slot) const {
  if (slot < 0) return nullptr;
  const auto& s = model_->slots_[slot];
  return (s.constant ? model_->constants_.data() : arena_.data()) + s.offset;
}

float* Session::write(int slot) { return arena_.data() + model_->slots_[slot].offset; }

void Session::run() {
  const auto& slots = model_->slots_;
  const auto hwc = [&](int slot) { return Hwc::of(slots[slot].shape, slots[slot].elements); };
  for (const auto& st : model_->steps_) {
    float* out = write(st.out);
    const auto n = slots[st.out].elements;
    const float* x = read(st.in[0]);
    switch (st.code) {
      case OpCode::Conv2D:
        conv2d(x, hwc(st.in[0]), read(st.in[1]), read(st.in[2]), st.kh, st.kw, st.stride_h, st.stride_w, st.pad, st.act,
               out, hwc(st.out), scratch_.data(), parallel_.get());
        break;
      case OpCode::DepthwiseConv2D:
        depthwise_conv2d(x, hwc(st.in[0]), read(st.in[1]), read(st.in[2]), st.kh, st.kw, st.stride_h, st.stride_w,
                         st.pad, st.act, out, hwc(st.out), parallel_.get());
        break;
      case OpCode::MaxPool2D:
        max_pool2d(x, hwc(st.in[0]), st.kh, st.kw, st.stride_h, st.stride_w, st.pad, st.act, out, hwc(st.out));
        break;
      case OpCode::Add: add(x, read(st.in[1]), n, st.act, out); break;
      case OpCode::Prelu: {
        const int c = hwc(st.out).c;
        prelu(x, read(st.in[1]), n / static_cast<std::size_t>(c), c, out);
        break;
      }
      case OpCode::Logistic: logistic(x, n, out); break;
      case OpCode::Reshape: std::copy(x, x + n, out); break;
      case OpCode::Pad: pad(x, hwc(st.in[0]), st.pad_before, st.pad_after, out, hwc(st.out)); break;
      case OpCode::ResizeBilinear:
        resize_bilinear(x, hwc(st.in[0]), st.align_corners, st.half_pixel_centers, out, hwc(st.out));
        break;
      case OpCode::Mean: mean_hw(x, hwc(st.in[0]), out); break;
      case OpCode::FullyConnected:
        fully_connected(x, static_cast<int>(slots[st.in[0]].elements), read(st.in[1]), read(st.in[2]),
                        static_cast<int>(n), st.act, out);
        break;
      case OpCode::Concatenation: {
        // At most a handful of inputs: a small fixed array keeps run() free of allocation.
        const float* inputs[8];
        const std::size_t k = st.in.size();
        if (k > 8) throw std::logic_error("concatenation of more than 8 inputs");
        for (std::size_t i = 0; i < k; ++i) inputs[i] = read(st.in[i]);
        concatenate(inputs, st.concat_inner.data(), k, st.concat_outer, out);
        break;
      }
      case OpCode::Dequantize: break;  // folded into constants at load
    }
  }
}

}  // namespace mimic::tflite
