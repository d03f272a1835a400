#pragma once
// HandLandmarker: MediaPipe Hands (HandLandmarkTrackingGpu, as the official JS solution runs
// it) on RGB images, in-process.
//
//   detect(image): static image mode. Palm detector on the letterboxed image, palm -> ROI,
//     landmark model on each 224x224 rotated crop.
//   track(frame): video mode. ROIs come from the previous frame's landmarks; the palm detector
//     runs only while fewer than max_hands hands are tracked (in the background if asked).
//
// One HandLandmarker per thread (it holds the model sessions' scratch); the models are shared.
#include <future>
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
  // That search for more hands on a thread of its own, beside the landmark model: the palms it
  // finds on frame k join the ROIs of frame k + 2 (always that frame, so results do not depend
  // on timing). Off: the palms join frame k's, as MediaPipe does. A search with no hand tracked
  // always runs in the frame.
  bool search_in_background = false;
};

class HandLandmarker {
 public:
  HandLandmarker(std::shared_ptr<const HandModels> models, HandLandmarkerOptions options = {});

  HandLandmarker(const HandLandmarker&) = delete;
  HandLandmarker& operator=(const HandLandmarker&) = delete;
  ~HandLandmarker();

  HandsResult detect(const RgbView& image);
  HandsResult track(const RgbView& frame);
  void reset_tracking();
  const HandLandmarkerOptions& options() const { return options_; }

 private:
  // The palm detector's input from the image (letterboxed), then its palms as landmark ROIs.
  void palm_input(const RgbView& image);
  std::vector<NormalizedRect> palms_found(int image_w, int image_h);
  std::vector<NormalizedRect> detect_palms(const RgbView& image);
  // The background search's palms (empty when none is running), once it has finished.
  std::vector<NormalizedRect> finish_search();
  // Runs the landmark model on each ROI; keeps the hands whose presence passes.
  std::vector<HandLandmarks> landmarks_in(const RgbView& image, const std::vector<NormalizedRect>& rois);

  std::shared_ptr<const HandModels> models_;
  HandLandmarkerOptions options_;
  tflite::Session palm_;
  tflite::Session landmark_;
  std::vector<NormalizedRect> tracked_;  // ROIs for the next frame (tracking mode)
  int frames_since_search_ = 0;
  std::future<std::vector<NormalizedRect>> search_;  // the background search, while it runs
  int search_age_ = 0;                               // frames since it started
};

// Reads one hand from the landmark model's raw outputs (TensorsToLandmarks, landmark
// projection, world-landmark projection, handedness). Exposed for tests.
HandLandmarks decode_hand(const float* landmarks, float presence, float handedness, const float* world,
                          const NormalizedRect& roi, int image_w, int image_h);

}  // namespace mimic::hands
