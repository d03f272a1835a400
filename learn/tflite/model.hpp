#pragma once
// A TensorFlow Lite model compiled for the runner, and the scratch state that runs it.
//
// Model is immutable once loaded (like Pinocchio's Model): fp16 weights dequantized once, conv
// filters re-laid out for GEMM, an execution plan, and a memory plan that packs every activation
// into one arena by lifetime. Session is the per-thread scratch (like Pinocchio's Data): the
// arena and the im2col buffer, allocated once, so run() allocates nothing.
//
// Only the ops and options the MediaPipe Hands models use are supported; anything else is
// rejected at load time with a ModelError naming the file, the op and the reason.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "learn/tflite/kernels.hpp"
#include "learn/tflite/model_file.hpp"

namespace mimic::tflite {

struct TensorInfo {
  std::string name;
  std::vector<int> shape;
  std::size_t elements() const;
};

class Model {
 public:
  // Reads and compiles a .tflite file. Throws ModelError (missing, unreadable, corrupt, unsupported).
  static Model load(const std::string& path);
  static Model compile(std::span<const std::uint8_t> bytes, const std::string& origin);

  const std::vector<TensorInfo>& inputs() const { return inputs_; }
  const std::vector<TensorInfo>& outputs() const { return outputs_; }
  const std::string& origin() const { return origin_; }
  std::size_t arena_floats() const { return arena_floats_; }
  std::size_t weight_floats() const { return constants_.size(); }
  std::size_t op_count() const { return steps_.size(); }

  // Where a tensor lives: in the model's constants or in a session's arena.
  struct Slot {
    bool constant = false;
    std::size_t offset = 0;
    std::vector<int> shape;
    std::size_t elements = 0;
  };
  struct Step {
    OpCode code{};
    std::vector<int> in;  // slot ids (-1 = absent optional input)
    int out = -1;
    Activation act = Activation::None;
    int kh = 1, kw = 1, stride_h = 1, stride_w = 1;
    Pad2D pad;
    int pad_before[4] = {0, 0, 0, 0}, pad_after[4] = {0, 0, 0, 0};
    bool align_corners = false, half_pixel_centers = false;
    std::size_t concat_outer = 1;
    std::vector<std::size_t> concat_inner;
  };

 private:
  friend class Session;
  friend class ModelBuilder;
  std::string origin_;
  std::vector<Slot> slots_;
  std::vector<Step> steps_;
  std::vector<float> constants_;
  std::size_t arena_floats_ = 0;
  std::size_t scratch_floats_ = 0;
  std::vector<int> input_slots_, output_slots_;
  std::vector<TensorInfo> inputs_, outputs_;
};

class Session {
 public:
  // `threads` > 1 splits the large convolutions across that many threads (this one included).
  explicit Session(std::shared_ptr<const Model> model, int threads = 1);
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  std::span<float> input(std::size_t i = 0);
  std::span<const float> output(std::size_t i) const;
  void run();
  const Model& model() const { return *model_; }

 private:
  const float* read(int slot) const;
  float* write(int slot);
  std::shared_ptr<const Model> model_;
  std::vector<float> arena_;
  std::vector<float> scratch_;
  std::unique_ptr<ParallelFor> parallel_;
};

}  // namespace mimic::tflite
