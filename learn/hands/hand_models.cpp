#include "learn/hands/hand_models.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace mimic::hands {
namespace {

std::string sha256_hex(const std::vector<std::uint8_t>& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &n, EVP_sha256(), nullptr);
  std::string hex;
  char buf[3];
  for (unsigned i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", digest[i]);
    hex += buf;
  }
  return hex;
}

struct ModelSpec {
  const char* file;
  const char* sha256;
};

// @mediapipe/hands@0.4.1675469240 (the release the oracle runs).
constexpr ModelSpec kPalmFull{"palm_detection_full.tflite", "2f25e740121983f68ffc05f99991d524dc0ea812134f6316a26125816941ee85"};
constexpr ModelSpec kPalmLite{"palm_detection_lite.tflite", "e9a4aaddf90dda56a87235303cf00e4c2d3fb28725f68fd88772997dac905c18"};
constexpr ModelSpec kLandmarkFull{"hand_landmark_full.tflite", "8c026882c9ec059ce0f8e75266bee5a9a23c341a40e0000df755374d3d1b9b68"};
constexpr ModelSpec kLandmarkLite{"hand_landmark_lite.tflite", "d7fde8ac11f8ce03f8663775bfc323f4fc9f2a38062b4f4efa142874ef5b2a48"};

std::shared_ptr<const tflite::Model> load_checked(const std::string& dir, const ModelSpec& spec) {
  const std::string path = dir + "/" + spec.file;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw tflite::ModelError(path + ": model file missing (run scripts/fetch_models, or pass --models-dir)");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw tflite::ModelError(path + ": cannot read model file");
  if (const auto got = sha256_hex(bytes); got != spec.sha256)
    throw tflite::ModelError(path + ": sha256 " + got.substr(0, 12) + "... is not the expected " +
                             std::string(spec.sha256).substr(0, 12) +
                             "... (corrupt, or another release; run scripts/fetch_models)");
  return std::make_shared<const tflite::Model>(tflite::Model::compile(bytes, path));
}

void expect_shapes(const tflite::Model& m, const std::vector<int>& input, const std::vector<std::size_t>& outputs) {
  bool ok = m.inputs().size() == 1 && m.inputs()[0].shape == input && m.outputs().size() == outputs.size();
  for (std::size_t i = 0; ok && i < outputs.size(); ++i) ok = m.outputs()[i].elements() == outputs[i];
  if (!ok) throw tflite::ModelError(m.origin() + ": unexpected input or output tensors for this model");
}

}  // namespace

std::shared_ptr<const HandModels> HandModels::load(const std::string& dir, ModelComplexity complexity) {
  auto models = std::make_shared<HandModels>();
  const bool full = complexity == ModelComplexity::full;
  models->complexity = complexity;
  models->palm = load_checked(dir, full ? kPalmFull : kPalmLite);
  models->landmark = load_checked(dir, full ? kLandmarkFull : kLandmarkLite);
  expect_shapes(*models->palm, {1, 192, 192, 3}, {2016 * 18, 2016});
  expect_shapes(*models->landmark, {1, 224, 224, 3}, {63, 1, 1, 63});
  return models;
}

std::string default_models_dir() {
  const char* env = std::getenv("MIMIC_MODELS_DIR");
  return env && *env ? env : MIMIC_MODELS_DIR_DEFAULT;
}

}  // namespace mimic::hands
