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

// The paper's eq. 6 with atan2, in Mimic's right-handed frames (t thumb tip, i index tip, w wrist):
//   yaw   = atan2(x_i - x_t, y_t - y_i), pitch = atan2(z_w - z_t, x_t - x_w)   (as printed),
//   roll  = atan2(z_t - z_i, y_t - y_i)   (the print's numerator negated: as printed, a roll of
//   +r about x read -r; the print's frame is left-handed, docs/paper-fidelity.md).
// Each angle is exact for a rotation about its own axis alone; a roll also reads as a pitch of
// atan(-(y_t - y_w) sin r / (x_t - x_w)) (the pitch uses the thumb tip, off the hand's x axis),
// and in a pinch (the tips meet) yaw and roll are ill-conditioned: palm_orientation is exact.
EulerYpr paper_orientation(const Landmarks3D& p);

// The palm frame: x from the wrist toward the middle of the index and pinky MCPs, z normal to
// the palm plane (wrist, index MCP, pinky MCP), y completing a right-handed frame (toward the
// thumb for a right hand). Identity for a right hand lying palm down, fingers along +x, the
// pose in which the paper's formula also gives zero angles. Nullopt when the plane degenerates.
std::optional<Quat> palm_orientation(const Landmarks3D& p);
std::optional<Quat> palm_orientation(const Vec3& wrist, const Vec3& index_mcp, const Vec3& pinky_mcp);

double thumb_index_distance(const Landmarks3D& p);

// The whole hand's closure, as an opening (docs/grasp.md): for each of the four fingers, the
// joint flexion phi (its MCP, PIP and DIP flexed alike) that brings its tip, along its own bone
// lengths, to its measured distance from the wrist; then 1 - mean(phi) / 90 deg. 1 for straight
// fingers, about 0.6 in a pinch or around an 8 cm object, 0 at 90 deg in every joint. Bone
// lengths and distances only, so the size of the hand drops out; linear in the joint angles, so
// halfway through a closing motion reads halfway between its open and closed levels.
double hand_opening(const Landmarks3D& p);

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
