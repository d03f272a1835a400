// Model compilation: validate every op against what the kernels support, fold DEQUANTIZE into
// fp32 constants, prepare conv filters, plan the arena.
#include "learn/tflite/model.hpp"

#include <cstring>
#include <fstream>
#include <functional>
#include <numeric>

#include "learn/tflite/gemm.hpp"
#include "learn/tflite/half.hpp"
#include "learn/tflite/memory_plan.hpp"

namespace mimic::tflite {

std::size_t TensorInfo::elements() const {
  return std::accumulate(shape.begin(), shape.end(), std::size_t{1},
                         [](std::size_t a, int d) { return a * static_cast<std::size_t>(d); });
}

class ModelBuilder {
 public:
  ModelBuilder(const ModelFile& file, Model& model) : file_(file), m_(model) {}

  void build() {
    m_.origin_ = file_.origin;
    // Constants are materialized lazily, on first use, straight into their final layout: the
    // fp16 weights never exist twice in fp32 (once dequantized, once re-laid out for GEMM).
    tensor_slot_.assign(file_.tensors.size(), -1);
    source_.assign(file_.tensors.size(), -1);
    std::size_t bound = 0, data_bytes = 0;
    for (std::size_t t = 0; t < file_.tensors.size(); ++t) {
      const auto& d = file_.tensors[t];
      if (d.quantized) fail("tensor '" + d.name + "'", "quantized tensors are not supported");
      if (d.sparse) fail("tensor '" + d.name + "'", "sparse tensors are not supported");
      data_bytes += d.data.size();
      if (!d.data.empty() && d.type == TensorType::Float32) {
        if (d.data.size() != count(d.shape) * 4) fail("tensor '" + d.name + "'", "buffer size does not match its shape");
        source_[t] = static_cast<int>(t), bound += count(d.shape);
      }
    }
    for (const auto& op : file_.ops)
      if (op.code == static_cast<int>(OpCode::Dequantize) && !op.outputs.empty() && op.outputs[0] >= 0 &&
          static_cast<std::size_t>(op.outputs[0]) < file_.tensors.size())
        bound += count(file_.tensors[op.outputs[0]].shape);
    // One allocation, no reallocation copies while loading; never more than the file's weights
    // can fill (fp16 doubles in fp32), whatever the shapes claim.
    m_.constants_.reserve(std::min(bound, data_bytes / 2));
    for (int t : file_.inputs) require_float_activation(t, "model input");
    for (std::size_t k = 0; k < file_.ops.size(); ++k) add_op(file_.ops[k], k);
    for (int t : file_.outputs) {
      if (tensor_slot_[t] < 0 || m_.slots_[tensor_slot_[t]].constant) fail("model output", "is not computed by any op");
    }
    for (int t : file_.inputs) m_.input_slots_.push_back(tensor_slot_[t]);
    for (int t : file_.outputs) m_.output_slots_.push_back(tensor_slot_[t]);
    for (int t : file_.inputs) m_.inputs_.push_back({file_.tensors[t].name, file_.tensors[t].shape});
    for (int t : file_.outputs) m_.outputs_.push_back({file_.tensors[t].name, file_.tensors[t].shape});
    compact_constants();
    plan();
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& why) const {
    throw ModelError(file_.origin + ": " + where + ": " + why);
  }

  // Elements of a shape; a shape past kMaxTensorElements (a hostile file's [65536, 65536, ...])
  // is refused rather than allocated.
  static constexpr std::size_t kMaxTensorElements = std::size_t{1} << 28;
  std::size_t count(const std::vector<int>& shape) const {
    std::size_t n = 1;
    for (int d : shape) {
      if (d < 0) return 0;
      if (d > 0 && n > kMaxTensorElements / static_cast<std::size_t>(d)) fail("a tensor", "has more than 2^28 elements");
      n *= static_cast<std::size_t>(d);
    }
    return n;
  }

  // The fp32 values of a constant tensor `t` (its own data, or the fp16 data it dequantizes).
  std::vector<float> values_of(int t) const {
    const auto& d = file_.tensors[source_[t]];
    const auto n = count(d.shape);
    std::vector<float> v(n);
    if (d.type == TensorType::Float32) {
      if (d.data.size() != n * 4) fail("tensor '" + d.name + "'", "buffer size does not match its shape");
      std::memcpy(v.data(), d.data.data(), n * 4);
    } else {
      if (d.data.size() != n * 2) fail("tensor '" + d.name + "'", "buffer size does not match its shape");
      for (std::size_t i = 0; i < n; ++i) {
        std::uint16_t h;
        std::memcpy(&h, d.data.data() + 2 * i, 2);
        v[i] = half_to_float(h);
      }
    }
    return v;
  }
  bool is_pending_constant(int t) const { return t >= 0 && tensor_slot_[t] < 0 && source_[t] >= 0; }

  std::vector<int> read_i32(int t, const std::string& what) const {
    const auto& d = file_.tensors[t];
    if (d.type != TensorType::Int32 || d.data.empty()) fail(what, "must be a constant int32 tensor");
    const auto n = count(d.shape);
    if (d.data.size() != n * 4) fail(what, "buffer size does not match its shape");
    std::vector<int> v(n);
    std::memcpy(v.data(), d.data.data(), n * 4);
    return v;
  }

  int add_constant(std::vector<int> shape, std::vector<float> values) {
    Model::Slot s;
    s.constant = true;
    s.offset = m_.constants_.size();
    s.shape = std::move(shape);
    s.elements = values.size();
    m_.constants_.insert(m_.constants_.end(), values.begin(), values.end());
    m_.slots_.push_back(std::move(s));
    return static_cast<int>(m_.slots_.size() - 1);
  }

  int activation_slot(int t) {
    if (tensor_slot_[t] >= 0) return tensor_slot_[t];
    Model::Slot s;
    s.shape = file_.tensors[t].shape;
    s.elements = count(s.shape);
    m_.slots_.push_back(std::move(s));
    return tensor_slot_[t] = static_cast<int>(m_.slots_.size() - 1);
  }

  void require_float_activation(int t, const std::string& what) {
    const auto& d = file_.tensors[t];
    if (d.type != TensorType::Float32) fail(what + " '" + d.name + "'", std::string("type ") + to_string(d.type) + ", expected float32");
    if (count(d.shape) == 0) fail(what + " '" + d.name + "'", "has an empty or dynamic shape");
    activation_slot(t);
  }

  // The tensor index of input i (a ModelError when the op has fewer).
  int tensor_input(const OpDesc& op, std::size_t i, const std::string& where) const {
    if (i >= op.inputs.size() || op.inputs[i] < 0) fail(where, "input " + std::to_string(i) + " is missing");
    return op.inputs[i];
  }

  // An input that must already exist (a model input, an earlier op's output or a constant).
  int input_slot(const OpDesc& op, std::size_t i, const std::string& where) {
    const int t = tensor_input(op, i, where);
    if (is_pending_constant(t)) tensor_slot_[t] = add_constant(file_.tensors[t].shape, values_of(t));
    const int s = tensor_slot_[t];
    if (s < 0) fail(where, "input '" + file_.tensors[t].name + "' is used before it is computed");
    return s;
  }
  const Model::Slot& slot(int s) const { return m_.slots_[s]; }

  Hwc hwc(const std::vector<int>& shape) const { return Hwc::of(shape, count(shape)); }

  void require_nhwc(const Model::Slot& s, const std::string& where, const std::string& what) const {
    if (s.shape.size() != 4 || s.shape[0] != 1) fail(where, what + " must be a batch-1 NHWC tensor");
  }

  void check_activation(Activation a, const std::string& where) const {
    if (a != Activation::None && a != Activation::Relu && a != Activation::Relu6 && a != Activation::ReluN1To1)
      fail(where, "fused activation " + std::to_string(static_cast<int>(a)) + " is not supported");
  }

  void add_op(const OpDesc& op, std::size_t index) {
    const std::string where = "op " + std::to_string(index) + " (" + op_name(op.code) + ")";
    if (op.outputs.size() != 1) fail(where, "ops with " + std::to_string(op.outputs.size()) + " outputs are not supported");
    const int out_t = op.outputs[0];
    const auto& o = op.options;

    if (op.code == static_cast<int>(OpCode::Dequantize)) {
      // Folded at load: the output becomes a constant, materialized when an op first reads it.
      if (op.inputs.empty() || op.inputs[0] < 0) fail(where, "input 0 is missing");
      const auto& src = file_.tensors[op.inputs[0]];
      if (src.type != TensorType::Float16 || src.data.empty()) fail(where, "only constant float16 inputs are supported");
      if (count(src.shape) != count(file_.tensors[out_t].shape)) fail(where, "element count changes");
      source_[out_t] = op.inputs[0];
      return;
    }

    Model::Step st;
    st.act = o.activation;
    check_activation(st.act, where);
    require_float_activation(out_t, where + " output");
    const auto& out_shape = file_.tensors[out_t].shape;

    switch (static_cast<OpCode>(op.code)) {
      case OpCode::Conv2D:
      case OpCode::DepthwiseConv2D: {
        const bool depthwise = op.code == static_cast<int>(OpCode::DepthwiseConv2D);
        if (o.dilation_h != 1 || o.dilation_w != 1) fail(where, "dilation is not supported");
        if (depthwise && o.depth_multiplier != 1) fail(where, "depth_multiplier other than 1 is not supported");
        const int x = input_slot(op, 0, where);
        require_nhwc(slot(x), where, "input");
        if (op.inputs.size() < 2 || op.inputs[1] < 0) fail(where, "input 1 is missing");
        const int filter_t = op.inputs[1];
        const bool filter_pending = !depthwise && is_pending_constant(filter_t);
        if (!filter_pending) input_slot(op, 1, where);
        const auto& ws = file_.tensors[filter_t].shape;
        if ((!filter_pending && !slot(tensor_slot_[filter_t]).constant) || ws.size() != 4)
          fail(where, "the filter must be a constant 4-D tensor");
        const Hwc in = hwc(slot(x).shape);
        st.kh = ws[1], st.kw = ws[2], st.stride_h = o.stride_h, st.stride_w = o.stride_w;
        if (st.stride_h < 1 || st.stride_w < 1) fail(where, "stride must be positive");
        const int cout = depthwise ? ws[3] : ws[0];
        if ((depthwise && (ws[0] != 1 || ws[3] != in.c)) || (!depthwise && ws[3] != in.c))
          fail(where, "filter shape does not match the input channels");
        set_window(st, o.padding, in, out_shape, cout, where);
        int bias = -1;
        if (op.inputs.size() > 2 && op.inputs[2] >= 0) {
          bias = input_slot(op, 2, where);
          if (!slot(bias).constant || slot(bias).elements != static_cast<std::size_t>(cout)) fail(where, "bias must be a constant of cout values");
        }
        int weights = tensor_slot_[filter_t];
        if (!depthwise) {
          const auto ohwi = filter_pending ? values_of(filter_t)
                                           : std::vector<float>(m_.constants_.begin() + static_cast<std::ptrdiff_t>(slot(weights).offset),
                                                                m_.constants_.begin() + static_cast<std::ptrdiff_t>(slot(weights).offset + slot(weights).elements));
          weights = add_constant({(cout + kPanel - 1) / kPanel, st.kh * st.kw * in.c, kPanel},
                                 prepare_conv_weights(ohwi.data(), cout, st.kh, st.kw, in.c));
          m_.scratch_floats_ = std::max(m_.scratch_floats_, conv_scratch_size(in, hwc(out_shape), st.kh, st.kw, st.stride_h, st.stride_w));
        }
        st.in = {x, weights, bias};
        break;
      }
      case OpCode::MaxPool2D: {
        const int x = input_slot(op, 0, where);
        require_nhwc(slot(x), where, "input");
        st.kh = o.filter_h, st.kw = o.filter_w, st.stride_h = o.stride_h, st.stride_w = o.stride_w;
        if (st.kh < 1 || st.kw < 1 || st.stride_h < 1 || st.stride_w < 1) fail(where, "filter and stride must be positive");
        const Hwc in = hwc(slot(x).shape);
        set_window(st, o.padding, in, out_shape, in.c, where);
        st.in = {x};
        break;
      }
      case OpCode::Add: {
        const int a = input_slot(op, 0, where), b = input_slot(op, 1, where);
        if (slot(a).shape != slot(b).shape || slot(a).shape != out_shape) fail(where, "broadcasting ADD is not supported");
        st.in = {a, b};
        break;
      }
      case OpCode::Prelu: {
        const int x = input_slot(op, 0, where), alpha = input_slot(op, 1, where);
        const int c = out_shape.empty() ? 1 : out_shape.back();
        if (slot(x).shape != out_shape) fail(where, "output shape differs from the input");
        if (!slot(alpha).constant || slot(alpha).elements != static_cast<std::size_t>(c))
          fail(where, "alpha must be a constant broadcast over the channel axis only");
        st.in = {x, alpha};
        break;
      }
      case OpCode::Logistic:
      case OpCode::Reshape: {
        const int x = input_slot(op, 0, where);
        if (slot(x).elements != count(out_shape)) fail(where, "element count changes");
        st.in = {x};
        break;
      }
      case OpCode::Pad: {
        const int x = input_slot(op, 0, where);
        require_nhwc(slot(x), where, "input");
        const auto p = read_i32(tensor_input(op, 1, where), where + " paddings");
        if (p.size() != 8) fail(where, "paddings must be 4x2");
        if (out_shape.size() != 4) fail(where, "output must be NHWC");
        for (int d = 0; d < 4; ++d) {
          st.pad_before[d] = p[2 * d], st.pad_after[d] = p[2 * d + 1];
          if (p[2 * d] < 0 || p[2 * d + 1] < 0) fail(where, "negative padding");
          if (slot(x).shape[d] + p[2 * d] + p[2 * d + 1] != out_shape[d]) fail(where, "output shape does not match the paddings");
        }
        if (st.pad_before[0] || st.pad_after[0]) fail(where, "padding the batch axis is not supported");
        st.in = {x};
        break;
      }
      case OpCode::ResizeBilinear: {
        const int x = input_slot(op, 0, where);
        require_nhwc(slot(x), where, "input");
        const auto size = read_i32(tensor_input(op, 1, where), where + " size");
        if (size.size() != 2 || out_shape.size() != 4 || size[0] != out_shape[1] || size[1] != out_shape[2] ||
            out_shape[3] != slot(x).shape[3])
          fail(where, "size does not match the output shape");
        if (o.align_corners && o.half_pixel_centers) fail(where, "align_corners with half_pixel_centers is invalid");
        st.align_corners = o.align_corners, st.half_pixel_centers = o.half_pixel_centers;
        st.in = {x};
        break;
      }
      case OpCode::Mean: {
        const int x = input_slot(op, 0, where);
        require_nhwc(slot(x), where, "input");
        auto axes = read_i32(tensor_input(op, 1, where), where + " axes");
        std::sort(axes.begin(), axes.end());
        if (axes != std::vector<int>{1, 2}) fail(where, "only the mean over axes [1, 2] is supported");
        if (count(out_shape) != static_cast<std::size_t>(slot(x).shape[3])) fail(where, "output shape does not match");
        st.in = {x};
        break;
      }
      case OpCode::FullyConnected: {
        if (o.weights_format != 0) fail(where, "shuffled weights are not supported");
        const int x = input_slot(op, 0, where), w = input_slot(op, 1, where);
        const auto& ws = slot(w).shape;
        if (!slot(w).constant || ws.size() != 2 || static_cast<std::size_t>(ws[1]) != slot(x).elements)
          fail(where, "weights must be a constant [cout, cin] matching a batch-1 input");
        if (count(out_shape) != static_cast<std::size_t>(ws[0])) fail(where, "output shape does not match the weights");
        int bias = -1;
        if (op.inputs.size() > 2 && op.inputs[2] >= 0) {
          bias = input_slot(op, 2, where);
          if (!slot(bias).constant || slot(bias).elements != static_cast<std::size_t>(ws[0])) fail(where, "bias must be a constant of cout values");
        }
        st.in = {x, w, bias};
        break;
      }
      case OpCode::Concatenation: {
        const int rank = static_cast<int>(out_shape.size());
        const int axis = o.axis < 0 ? o.axis + rank : o.axis;
        if (axis < 0 || axis >= rank) fail(where, "axis out of range");
        if (op.inputs.size() > 8) fail(where, "more than 8 inputs are not supported");
        st.concat_outer = 1;
        for (int d = 0; d < axis; ++d) st.concat_outer *= static_cast<std::size_t>(out_shape[d]);
        int along = 0;
        for (std::size_t i = 0; i < op.inputs.size(); ++i) {
          const int x = input_slot(op, i, where);
          const auto& s = slot(x).shape;
          if (static_cast<int>(s.size()) != rank) fail(where, "inputs differ in rank");
          std::size_t inner = 1;
          for (int d = 0; d < rank; ++d) {
            if (d != axis && s[d] != out_shape[d]) fail(where, "inputs differ off the concatenation axis");
            if (d >= axis) inner *= static_cast<std::size_t>(s[d]);
          }
          along += s[axis];
          st.in.push_back(x);
          st.concat_inner.push_back(inner);
        }
        if (along != out_shape[axis]) fail(where, "output size along the axis does not match");
        break;
      }
      default:
        fail(where, "unsupported op (the runner implements the ops of the MediaPipe Hands models only)");
    }
    st.code = static_cast<OpCode>(op.code);
    st.out = tensor_slot_[out_t];
    m_.steps_.push_back(std::move(st));
  }

  void set_window(Model::Step& st, Padding padding, Hwc in, const std::vector<int>& out_shape, int cout,
                  const std::string& where) const {
    if (padding != Padding::Same && padding != Padding::Valid) fail(where, "unknown padding");
    const auto wy = window_1d(padding, in.h, st.kh, st.stride_h);
    const auto wx = window_1d(padding, in.w, st.kw, st.stride_w);
    if (out_shape.size() != 4 || out_shape[1] != wy.out || out_shape[2] != wx.out || out_shape[3] != cout)
      fail(where, "output shape does not match the window");
    st.pad = {wy.before, wx.before, wy.after, wx.after};
  }

  // Drops the constants no step reads (the fp16-folded filters that were re-laid out for GEMM).
  void compact_constants() {
    std::vector<bool> used(m_.slots_.size(), false);
    for (const auto& st : m_.steps_)
      for (int s : st.in)
        if (s >= 0) used[s] = true;
    // In place: slots were appended in offset order, so every kept block moves towards the front.
    std::size_t end = 0;
    for (std::size_t s = 0; s < m_.slots_.size(); ++s) {
      auto& slot = m_.slots_[s];
      if (!slot.constant) continue;
      if (!used[s]) {
        slot.elements = 0, slot.offset = 0;
        continue;
      }
      std::memmove(m_.constants_.data() + end, m_.constants_.data() + slot.offset, slot.elements * sizeof(float));
      slot.offset = end;
      end += slot.elements;
    }
    m_.constants_.resize(end);
  }

  void plan() {
    // Lifetimes of the arena slots, in step indices; inputs live from before the first step,
    // outputs until after the last.
    std::vector<int> arena_ids;
    std::vector<int> index_of(m_.slots_.size(), -1);
    std::vector<Lifetime> lifetimes;
    for (std::size_t s = 0; s < m_.slots_.size(); ++s) {
      if (m_.slots_[s].constant) continue;
      index_of[s] = static_cast<int>(lifetimes.size());
      lifetimes.push_back({m_.slots_[s].elements, 1 << 30, -1});
      arena_ids.push_back(static_cast<int>(s));
    }
    const int end = static_cast<int>(m_.steps_.size());
    for (int s : m_.input_slots_) lifetimes[index_of[s]].first = -1;
    for (int k = 0; k < end; ++k) {
      const auto& st = m_.steps_[k];
      auto& o = lifetimes[index_of[st.out]];
      o.first = std::min(o.first, k);
      o.last = std::max(o.last, k);
      for (int s : st.in) {
        if (s >= 0 && index_of[s] >= 0) lifetimes[index_of[s]].last = std::max(lifetimes[index_of[s]].last, k);
      }
    }
    for (int s : m_.output_slots_) lifetimes[index_of[s]].last = end;
    for (auto& l : lifetimes) {
      if (l.first > l.last) l.first = l.last = -2;  // never used: still gets a (shared) place
    }
    const auto p = plan_memory(lifetimes);
    for (std::size_t i = 0; i < arena_ids.size(); ++i) m_.slots_[arena_ids[i]].offset = p.offsets[i];
    m_.arena_floats_ = p.total;
  }

  const ModelFile& file_;
  Model& m_;
  std::vector<int> tensor_slot_;
  std::vector<int> source_;  // constant tensors: the file tensor holding their data (-1: none)
};

Model Model::compile(std::span<const std::uint8_t> bytes, const std::string& origin) {
  const auto file = parse_model_file(bytes, origin);
  Model m;
  ModelBuilder(file, m).build();
  return m;
}

Model Model::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot open model file (missing? run scripts/fetch_models)");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ModelError(path + ": cannot read model file");
  return compile(bytes, path);
}

}  // namespace mimic::tflite
