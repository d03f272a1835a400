#pragma once
// Hand features from the 21 MediaPipe landmarks in 3D (base frame): wrist position, hand
// orientation, thumb-index distance and the grasp flag (paper section III-A).
#include <array>
#include <optional>

#include "core/hand_track.hpp"
#include "core/learn_params.hpp"

namespace mimic {

namespace landmark {
inline constexpr int wrist = 0, thumb_tip = 4, index_mcp = 5, index_tip = 8, pinky_mcp = 17;
inline constexpr int count = 21;
}  // namespace landmark

using Landmarks3D = std::array<Vec3, landmark::count>;

// The paper's eq. 7 with atan2 on the same numerators and denominators:
//   yaw   = atan2(x_i - x_t, y_t - y_i), pitch = atan2(z_w - z_t, x_t - x_w),
//   roll  = atan2(z_i - z_t, y_t - y_i)   (t thumb tip, i index tip, w wrist).
EulerYpr paper_orientation(const Landmarks3D& p);

// The palm frame: x from the wrist toward the middle of the index and pinky MCPs, z normal to
// the palm plane (wrist, index MCP, pinky MCP), y completing a right-handed frame (toward the
// thumb for a right hand). Identity for a right hand lying palm down, fingers along +x, the
// pose in which the paper's formula also gives zero angles. Nullopt when the plane degenerates.
std::optional<Quat> palm_orientation(const Landmarks3D& p);

double thumb_index_distance(const Landmarks3D& p);

// Grasp flag with optional hysteresis: closes below `threshold`, reopens above `release`.
class GraspDetector {
 public:
  explicit GraspDetector(double threshold, std::optional<double> release = std::nullopt)
      : close_below_(threshold), open_above_(release.value_or(threshold)) {}
  bool update(double thumb_index);
  bool closed() const { return closed_; }

 private:
  double close_below_, open_above_;
  bool closed_ = false;
};

// One HandTrack sample from a frame's landmarks (valid, not yet thresholded: grasp is set by the
// caller's GraspDetector so hysteresis spans frames).
HandSample hand_sample(double t, const Landmarks3D& p, OrientationFeature feature);

}  // namespace mimic
