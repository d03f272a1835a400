// Fuzzes the .tflite loader: the flatbuffer reader (offsets, vectors, strings, unions), the
// checks of ops, shapes and options, the memory plan; and, for models small enough, one run.
// The only way out allowed is ModelError.
#include <cstdint>
#include <memory>
#include <span>

#include "learn/tflite/model.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mimic::tflite;
  try {
    auto model = std::make_shared<const Model>(Model::compile(std::span(data, size), "fuzz.tflite"));
    // A run is bounded by the arena (activations) the plan gives: keep it small.
    if (model->arena_floats() <= (1u << 16) && model->weight_floats() <= (1u << 16)) {
      Session session(model);
      session.run();
    }
  } catch (const ModelError& e) {
    mimic::fuzz::expected(e);
  }
  return 0;
}
