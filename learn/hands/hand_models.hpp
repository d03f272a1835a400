#pragma once
// The two MediaPipe Hands models of one complexity, loaded once and shared (immutable) by every
// HandLandmarker. Files and digests are those scripts/fetch_models installs.
#include <memory>
#include <string>

#include "learn/tflite/model.hpp"

namespace mimic::hands {

enum class ModelComplexity { lite = 0, full = 1 };

struct HandModels {
  std::shared_ptr<const tflite::Model> palm;      // palm_detection_{full,lite}.tflite
  std::shared_ptr<const tflite::Model> landmark;  // hand_landmark_{full,lite}.tflite
  ModelComplexity complexity = ModelComplexity::full;

  // Loads from `dir`, checking each file's sha256 and its tensor shapes. Throws
  // tflite::ModelError naming the file (missing, unreadable, corrupt or another release).
  static std::shared_ptr<const HandModels> load(const std::string& dir, ModelComplexity complexity);
};

// The models folder compiled in (the repository's models/, where scripts/fetch_models puts
// them); MIMIC_MODELS_DIR overrides it.
std::string default_models_dir();

}  // namespace mimic::hands
