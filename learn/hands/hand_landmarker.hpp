#pragma once
// HandLandmarker: MediaPipe Hands (HandLandmarkTrackingGpu, as the official JS solution runs
// it) on RGB images, in-process.
//
//   detect(image): static image mode. Palm detector on the letterboxed image, palm -> ROI,
//     landmark model on each 224x224 rotated crop.
//   track(frame): video mode. ROIs come from the previous frame's landmarks; the palm detector
//     runs only while fewer than max_hands hands are tracked.
//
// One HandLandmarker per thread (it holds the model sessions' scratch); the models are shared.
#include <memory>
#include <vector>

#include "core/hand_landmarks.hpp"
#include "learn/hands/hand_models.hpp"
#include "core/image.hpp"
#include "learn/tflite/model.hpp"

namespace mimic::hands {

struct HandLandmarkerOptions {
  int max_hands = 2;                      // maxNumHands
  double min_detection_confidence = 0.5;  // palm score threshold
  double min_presence_confidence = 0.5;   // minTrackingConfidence: the hand-presence threshold
  int threads = 1;                        // per model session
  // While some but fewer than max_hands hands are tracked, the palm detector looks for the others
  // on every Nth frame (1: every frame, as MediaPipe does). With none tracked it runs every frame.
  int search_every = 1;
};

class HandLandmarker {
 public:
  HandLandmarker(std::shared_ptr<const HandModels> models, HandLandmarkerOptions options = {});

  HandsResult detect(const RgbView& image);
  HandsResult track(const RgbView& frame);
  void reset_tracking() { tracked_.clear(), frames_since_search_ = 0; }
  const HandLandmarkerOptions& options() const { return options_; }

 private:
  std::vector<NormalizedRect> detect_palms(const RgbView& image);
  // Runs the landmark model on each ROI; keeps the hands whose presence passes.
  std::vector<HandLandmarks> landmarks_in(const RgbView& image, const std::vector<NormalizedRect>& rois);

  std::shared_ptr<const HandModels> models_;
  HandLandmarkerOptions options_;
  tflite::Session palm_;
  tflite::Session landmark_;
  std::vector<NormalizedRect> tracked_;  // ROIs for the next frame (tracking mode)
  int frames_since_search_ = 0;
};

// Reads one hand from the landmark model's raw outputs (TensorsToLandmarks, landmark
// projection, world-landmark projection, handedness). Exposed for tests.
HandLandmarks decode_hand(const float* landmarks, float presence, float handedness, const float* world,
                          const NormalizedRect& roi, int image_w, int image_h);

}  // namespace mimic::hands
