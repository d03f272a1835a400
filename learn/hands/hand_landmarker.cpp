#include "learn/hands/hand_landmarker.hpp"

#include <cmath>

#include "learn/hands/image_to_tensor.hpp"
#include "learn/hands/palm_detection.hpp"
#include "learn/hands/roi.hpp"

namespace mimic::hands {
namespace {
constexpr int kPalmSize = 192;
constexpr int kCropSize = 224;
constexpr double kNormalizeZ = 0.4;  // TensorsToLandmarksCalculator normalize_z

// The crop of a landmark ROI: square in pixels, so its letterbox padding is ~0 but not exactly.
struct Crop {
  PixelRect rect;
  Letterbox box;
};
Crop crop_of(const NormalizedRect& roi, int image_w, int image_h) {
  const auto box = letterbox(roi.width * image_w, roi.height * image_h, kCropSize, kCropSize);
  return {{roi.x_center * image_w, roi.y_center * image_h, box.width, box.height, roi.rotation}, box};
}
}  // namespace

HandLandmarker::HandLandmarker(std::shared_ptr<const HandModels> models, HandLandmarkerOptions options)
    : models_(std::move(models)),
      options_(options),
      palm_(models_->palm, options.threads),
      landmark_(models_->landmark, options.threads) {}

HandLandmarker::~HandLandmarker() {
  if (search_.valid()) search_.wait();  // it uses this object's palm session
}

void HandLandmarker::palm_input(const RgbView& image) {
  const auto box = letterbox(image.width, image.height, kPalmSize, kPalmSize);
  image_to_tensor(image, {image.width / 2.0, image.height / 2.0, box.width, box.height, 0.0}, kPalmSize, kPalmSize,
                  Border::zero, palm_.input().data());
}

std::vector<NormalizedRect> HandLandmarker::palms_found(int image_w, int image_h) {
  const auto box = letterbox(image_w, image_h, kPalmSize, kPalmSize);
  palm_.run();
  auto palms = weighted_nms(decode_palms(palm_.output(0).data(), palm_.output(1).data(), options_.min_detection_confidence));
  if (static_cast<int>(palms.size()) > options_.max_hands) palms.resize(options_.max_hands);
  std::vector<NormalizedRect> rois;
  for (auto& p : palms) {
    remove_letterbox(p, box.pad_x, box.pad_y);
    rois.push_back(palm_to_roi(p, image_w, image_h));
  }
  return rois;
}

std::vector<NormalizedRect> HandLandmarker::detect_palms(const RgbView& image) {
  finish_search();  // the palm session is the background search's until it ends
  palm_input(image);
  return palms_found(image.width, image.height);
}

std::vector<NormalizedRect> HandLandmarker::finish_search() {
  if (!search_.valid()) return {};
  return search_.get();
}

void HandLandmarker::reset_tracking() {
  finish_search();
  tracked_.clear();
  frames_since_search_ = 0;
}

std::vector<HandLandmarks> HandLandmarker::landmarks_in(const RgbView& image, const std::vector<NormalizedRect>& rois) {
  std::vector<HandLandmarks> hands;
  for (const auto& roi : rois) {
    const auto crop = crop_of(roi, image.width, image.height);
    image_to_tensor(image, crop.rect, kCropSize, kCropSize, Border::replicate, landmark_.input().data());
    landmark_.run();
    const float presence = landmark_.output(1)[0];
    if (!(presence > options_.min_presence_confidence)) continue;  // ThresholdingCalculator: strict >
    hands.push_back(decode_hand(landmark_.output(0).data(), presence, landmark_.output(2)[0],
                                landmark_.output(3).data(), roi, image.width, image.height));
  }
  return hands;
}

HandsResult HandLandmarker::detect(const RgbView& image) {
  HandsResult r;
  r.width = image.width, r.height = image.height;
  r.palm_detector_ran = true;
  r.hands = landmarks_in(image, associate(detect_palms(image)));
  return r;
}

HandsResult HandLandmarker::track(const RgbView& frame) {
  HandsResult r;
  r.width = frame.width, r.height = frame.height;
  std::vector<NormalizedRect> rois;
  // A background search's palms join the frame two after its own (or this one, when no hand is
  // tracked and the detector is needed now).
  if (search_.valid() && (tracked_.empty() || ++search_age_ >= 2)) rois = finish_search();
  if (static_cast<int>(tracked_.size()) < options_.max_hands &&
      (tracked_.empty() || ++frames_since_search_ >= options_.search_every)) {
    r.palm_detector_ran = true;
    frames_since_search_ = 0;
    if (options_.search_in_background && !tracked_.empty() && !search_.valid()) {
      palm_input(frame);  // the frame is the caller's only during this call
      search_age_ = 0;
      search_ = std::async(std::launch::async, [this, w = frame.width, h = frame.height] { return palms_found(w, h); });
    } else {
      const auto earlier = finish_search();
      rois.insert(rois.end(), earlier.begin(), earlier.end());
      const auto palms = detect_palms(frame);
      rois.insert(rois.end(), palms.begin(), palms.end());
    }
  }
  // Palm rects first, then last frame's landmark rects: on overlap the tracked hand wins.
  rois.insert(rois.end(), tracked_.begin(), tracked_.end());
  r.hands = landmarks_in(frame, associate(rois));
  tracked_.clear();
  for (const auto& h : r.hands) tracked_.push_back(landmarks_to_roi(h.image, frame.width, frame.height));
  return r;
}

HandLandmarks decode_hand(const float* landmarks, float presence, float handedness, const float* world,
                          const NormalizedRect& roi, int image_w, int image_h) {
  HandLandmarks h;
  const auto box = crop_of(roi, image_w, image_h).box;
  const double c = std::cos(roi.rotation), s = std::sin(roi.rotation);
  for (int i = 0; i < kHandLandmarks; ++i) {
    // Crop pixels -> normalized crop coordinates, letterbox removed.
    const double xn = (landmarks[3 * i] / kCropSize - box.pad_x) / (1 - 2 * box.pad_x);
    const double yn = (landmarks[3 * i + 1] / kCropSize - box.pad_y) / (1 - 2 * box.pad_y);
    const double zn = landmarks[3 * i + 2] / kCropSize / kNormalizeZ / (1 - 2 * box.pad_x);
    const double dx = xn - 0.5, dy = yn - 0.5;
    h.image[i] = {(c * dx - s * dy) * roi.width + roi.x_center, (s * dx + c * dy) * roi.height + roi.y_center,
                  zn * roi.width};
    const double wx = world[3 * i], wy = world[3 * i + 1], wz = world[3 * i + 2];
    h.world[i] = {c * wx - s * wy, s * wx + c * wy, wz};
  }
  // Binary classification over handedness.txt = {Left, Right}: p is the probability of "Left".
  const double p = handedness;
  h.label_index = p >= 0.5 ? 0 : 1;
  h.label = p >= 0.5 ? "Left" : "Right";
  h.label_score = p >= 0.5 ? p : 1 - p;
  h.anatomical = p >= 0.5 ? "right" : "left";  // MediaPipe labels assume a mirrored image
  h.presence = presence;
  h.roi = roi;
  return h;
}

}  // namespace mimic::hands
