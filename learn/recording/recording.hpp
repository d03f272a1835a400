#pragma once
// An RGB-D recording as a stream of frames: color (RGB, 8 bit) and depth (16 bit, aligned to
// color) with a timestamp, plus what is known about the camera. Frames are decoded one at a time;
// a FrameSource never holds the whole recording.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera.hpp"
#include "core/image.hpp"

namespace mimic::recording {

enum class HandChoice { largest, left, right };  // which hand to follow (anatomical)
HandChoice parse_hand_choice(const std::string& s, const std::string& field);
const char* to_string(HandChoice h);

// 21 landmark pixels (x right, y down) given in the recording, so no network runs.
using Landmarks2D = std::array<Eigen::Vector2d, 21>;

struct RecordingInfo {
  std::string layout;                   // "open3d", "tum", "realsense_bag"
  CameraModel camera;                   // intrinsics and camera-to-base
  double metres_per_unit = 0.001;       // depth units
  std::size_t frames = 0;
  HandChoice hand = HandChoice::largest;
  // Per frame (empty: none given): nullopt = no hand in that frame.
  std::vector<std::optional<Landmarks2D>> landmarks;
};

struct RgbdFrame {
  std::size_t index = 0;
  double t = 0;  // seconds since the first frame
  RgbImage color;
  DepthImage depth;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  const RecordingInfo& info() const { return info_; }
  // The next frame, or false at the end. Throws InputError("recording", ...) on a bad frame.
  virtual bool next(RgbdFrame& frame) = 0;

 protected:
  RecordingInfo info_;
};

// Opens an extracted folder of frames (Open3D or TUM layout, optional mimic.json).
std::unique_ptr<FrameSource> open_frame_folder(const std::string& folder);

}  // namespace mimic::recording
