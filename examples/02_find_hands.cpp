// 02: find hands in one image with MediaPipe Hands, run in-process.
//
//   02_find_hands models/ ../shared/testdata/hands/victory.jpg
//
// The models are loaded once (checked by sha256) and shared; a HandLandmarker holds the sessions'
// scratch, so make one per thread. detect() is static-image mode: the palm detector runs on the
// whole image, then the landmark model on a crop around each palm.
#include <cstdio>

#include "learn/hands/hand_landmarker.hpp"
#include "learn/hands/hand_models.hpp"
#include "learn/imageio/image_file.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MODELS_DIR IMAGE\n", argv[0]);
    return 2;
  }
  namespace hands = mimic::hands;
  const auto models = hands::HandModels::load(argv[1], hands::ModelComplexity::full);
  hands::HandLandmarker landmarker(models);  // default options: up to 2 hands, thresholds 0.5

  const mimic::RgbImage image = hands::read_image(argv[2]);  // RGB, EXIF orientation applied
  const mimic::HandsResult result = landmarker.detect(image.view());

  std::printf("%dx%d image: %zu hand(s)\n", result.width, result.height, result.hands.size());
  for (const mimic::HandLandmarks& hand : result.hands) {
    // Landmarks are normalized to the image size; index 0 is the wrist.
    const Eigen::Vector3d& wrist = hand.image[0];
    // MediaPipe labels assume a mirrored selfie image; `anatomical` is the hand for an ordinary
    // camera (a "Left" label is the person's right hand).
    std::printf("  %s hand (label %s, score %.2f, presence %.2f): wrist at pixel (%.0f, %.0f)\n",
                hand.anatomical.c_str(), hand.label.c_str(), hand.label_score, hand.presence,
                wrist.x() * result.width, wrist.y() * result.height);
  }
  return 0;
}
