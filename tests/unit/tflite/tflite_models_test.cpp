// The runner on the four MediaPipe Hands models: load-time facts, and raw outputs against the
// reference tensors (../shared/testdata/hands/reference-tensors, the numpy port that matches
// Google's runtime) given the very same input tensors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "learn/tflite/model.hpp"
#include "tests/support/npz.hpp"
#include "tests/support/test_paths.hpp"

namespace mimic::tflite {
namespace {

using test::models_dir;
using test::testdata_dir;

std::shared_ptr<const Model> load(const std::string& name) {
  return std::make_shared<const Model>(Model::load(models_dir() + "/" + name));
}

// max |a - b| / (1 + |b|): relative for large logits, absolute near zero.
double max_error(std::span<const float> got, const std::vector<double>& want) {
  EXPECT_EQ(got.size(), want.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(got.size(), want.size()); ++i)
    worst = std::max(worst, std::abs(got[i] - want[i]) / (1 + std::abs(want[i])));
  return worst;
}

TEST(TfliteModels, ShapesAndSizesOfTheFourModels) {
  for (const char* name : {"palm_detection_full.tflite", "palm_detection_lite.tflite"}) {
    const auto m = load(name);
    ASSERT_EQ(m->inputs().size(), 1u);
    EXPECT_EQ(m->inputs()[0].shape, (std::vector<int>{1, 192, 192, 3}));
    ASSERT_EQ(m->outputs().size(), 2u);
    EXPECT_EQ(m->outputs()[0].shape, (std::vector<int>{1, 2016, 18}));
    EXPECT_EQ(m->outputs()[1].shape, (std::vector<int>{1, 2016, 1}));
  }
  for (const char* name : {"hand_landmark_full.tflite", "hand_landmark_lite.tflite"}) {
    const auto m = load(name);
    EXPECT_EQ(m->inputs()[0].shape, (std::vector<int>{1, 224, 224, 3}));
    ASSERT_EQ(m->outputs().size(), 4u);
    EXPECT_EQ(m->outputs()[0].elements(), 63u);
    EXPECT_EQ(m->outputs()[3].elements(), 63u);
  }
  // DEQUANTIZE is folded away: only compute ops remain (272 - 133 for the full palm model).
  EXPECT_EQ(load("palm_detection_full.tflite")->op_count(), 139u);
  EXPECT_EQ(load("hand_landmark_full.tflite")->op_count(), 63u);
  // The arena packs activations by lifetime: far below the sum of all activation sizes.
  EXPECT_LT(load("palm_detection_full.tflite")->arena_floats(), 2'000'000u);
}

void expect_palm_outputs_match(const std::string& model, const std::string& image, double tolerance) {
  const auto ref = test::read_npz(testdata_dir() + "/hands/reference-tensors/" + image + ".npz");
  Session s(load(model));
  const auto& in = ref.at("palm_input").values;
  std::transform(in.begin(), in.end(), s.input().begin(), [](double v) { return static_cast<float>(v); });
  s.run();
  EXPECT_LT(max_error(s.output(0), ref.at("palm_raw_boxes").values), tolerance) << image;
  EXPECT_LT(max_error(s.output(1), ref.at("palm_raw_scores").values), tolerance) << image;
}

void expect_landmark_outputs_match(const std::string& model, const std::string& image, double tolerance) {
  const auto ref = test::read_npz(testdata_dir() + "/hands/reference-tensors/" + image + ".npz");
  Session s(load(model));
  const auto& in = ref.at("crop_input_0").values;
  std::transform(in.begin(), in.end(), s.input().begin(), [](double v) { return static_cast<float>(v); });
  s.run();
  EXPECT_LT(max_error(s.output(0), ref.at("lm_raw_landmarks_0").values), tolerance) << image;
  EXPECT_LT(max_error(s.output(1), ref.at("lm_raw_presence_0").values), tolerance) << image;
  EXPECT_LT(max_error(s.output(2), ref.at("lm_raw_handedness_0").values), tolerance) << image;
  EXPECT_LT(max_error(s.output(3), ref.at("lm_raw_world_0").values), tolerance) << image;
}

TEST(TfliteModels, PalmDetectorMatchesReferenceTensors) {
  for (const char* image : {"thumbs_up", "pointing_up", "victory"})
    expect_palm_outputs_match("palm_detection_full.tflite", image, 2e-4);
}

TEST(TfliteModels, LandmarkModelMatchesReferenceTensors) {
  for (const char* image : {"thumbs_up", "pointing_up", "victory"})
    expect_landmark_outputs_match("hand_landmark_full.tflite", image, 2e-5);
}

TEST(TfliteModels, ThreadedSessionGivesTheSameOutputs) {
  const auto model = load("hand_landmark_full.tflite");
  Session one(model, 1), two(model, 2);
  const auto ref = test::read_npz(testdata_dir() + "/hands/reference-tensors/thumbs_up.npz");
  const auto& in = ref.at("crop_input_0").values;
  std::transform(in.begin(), in.end(), one.input().begin(), [](double v) { return static_cast<float>(v); });
  std::transform(in.begin(), in.end(), two.input().begin(), [](double v) { return static_cast<float>(v); });
  one.run();
  two.run();
  // Equal up to float rounding: the GEMM's blocking (so its summation order) follows the rows
  // each thread takes.
  for (std::size_t k = 0; k < 4; ++k) {
    const auto a = one.output(k), b = two.output(k);
    EXPECT_LT(max_error(b, std::vector<double>(a.begin(), a.end())), 1e-5) << "output " << k;
  }
}

TEST(TfliteModels, MissingTruncatedAndForeignFilesGiveOneErrorNamingThePath) {
  const auto expect_error = [](const std::string& path, const std::string& fragment) {
    try {
      Model::load(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const ModelError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  const auto dir = ::testing::TempDir();
  expect_error(dir + "/no-such-model.tflite", "cannot open");
  std::ifstream src(models_dir() + "/hand_landmark_lite.tflite", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(src)), std::istreambuf_iterator<char>());
  const std::string truncated = dir + "/truncated.tflite";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  expect_error(truncated, "corrupt");
  const std::string foreign = dir + "/foreign.tflite";
  std::ofstream(foreign, std::ios::binary) << "PK\x03\x04 this is a zip file, not a model";
  expect_error(foreign, "not a TensorFlow Lite file");
  // Flip bytes across the whole file: whatever breaks, loading must throw or succeed, never crash.
  for (std::size_t step = 997; step < bytes.size(); step += 104729) {
    std::string damaged = bytes;
    for (std::size_t i = step % 4096; i < damaged.size(); i += step) damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
    std::vector<std::uint8_t> data(damaged.begin(), damaged.end());
    try {
      Model::compile(data, "damaged");
    } catch (const ModelError&) {
    }
  }
}

// A few steps of the FlatBuffers layout, to damage one field of a real model on purpose.
struct FlatEdit {
  std::string bytes;
  template <class T>
  T get(std::size_t at) const {
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    return v;
  }
  template <class T>
  void set(std::size_t at, T v) {
    std::memcpy(bytes.data() + at, &v, sizeof v);
  }
  std::size_t deref(std::size_t at) const { return at + get<std::uint32_t>(at); }
  // Position of field `f` of the table at `table`, 0 when the field is absent.
  std::size_t field(std::size_t table, int f) const {
    const std::size_t vt = table - get<std::int32_t>(table);
    const std::size_t slot = 4 + 2 * static_cast<std::size_t>(f);
    if (slot + 2 > get<std::uint16_t>(vt)) return 0;
    const auto off = get<std::uint16_t>(vt + slot);
    return off ? table + off : 0;
  }
  std::size_t element(std::size_t vector, std::size_t i) const { return deref(vector + 4 + 4 * i); }
  std::vector<std::uint8_t> data() const { return {bytes.begin(), bytes.end()}; }
};

FlatEdit read_model_bytes(const std::string& name) {
  std::ifstream in(models_dir() + "/" + name, std::ios::binary);
  return {std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>())};
}

void expect_rejected(const FlatEdit& edit, const std::string& fragment) {
  try {
    Model::compile(edit.data(), "edited.tflite");
    ADD_FAILURE() << "loaded; expected an error with '" << fragment << "'";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("edited.tflite: ", 0), 0u) << e.what();
  }
}

TEST(TfliteModels, UnsupportedOpsAndOptionsAreRejectedAtLoadNamingThem) {
  auto edit = read_model_bytes("hand_landmark_full.tflite");
  const std::size_t root = edit.deref(0);
  const std::size_t codes = edit.deref(edit.field(root, 1));
  // Every op code becomes MUL (18), which the runner does not implement.
  auto mul = edit;
  for (std::size_t i = 0; i < mul.get<std::uint32_t>(codes); ++i) {
    const std::size_t code = mul.element(codes, i);
    if (const auto f = mul.field(code, 3)) mul.set<std::int32_t>(f, 18);
    if (const auto f = mul.field(code, 0)) mul.set<std::int8_t>(f, 18);
  }
  expect_rejected(mul, "builtin op 18): unsupported op");

  // The stem convolution's fused RELU6 becomes TANH.
  const std::size_t subgraph = edit.element(edit.deref(edit.field(root, 2)), 0);
  const std::size_t ops = edit.deref(edit.field(subgraph, 3));
  bool edited = false;
  for (std::size_t i = 0; i < edit.get<std::uint32_t>(ops) && !edited; ++i) {
    const std::size_t op = edit.element(ops, i);
    const auto index_at = edit.field(op, 0);  // absent when 0, the default
    const auto code_index = index_at ? edit.get<std::uint32_t>(index_at) : 0u;
    const std::size_t code = edit.element(codes, code_index);
    const auto builtin = edit.field(code, 3) ? edit.get<std::int32_t>(edit.field(code, 3))
                         : edit.field(code, 0) ? edit.get<std::int8_t>(edit.field(code, 0))
                                               : 0;
    if (builtin != 3 || !edit.field(op, 4)) continue;
    const std::size_t options = edit.deref(edit.field(op, 4));
    if (const auto act = edit.field(options, 3); act && edit.get<std::int8_t>(act) == 3) {
      auto tanh = edit;
      tanh.set<std::int8_t>(act, 4);
      expect_rejected(tanh, "fused activation 4 is not supported");
      edited = true;
    }
  }
  EXPECT_TRUE(edited) << "no CONV_2D with a fused RELU6 found";
}

}  // namespace
}  // namespace mimic::tflite
