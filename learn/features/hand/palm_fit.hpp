#pragma once
// The hand's orientation from its rigid palm (docs/hand-3d.md, "The orientation: the rigid palm
// fitted through the camera").
//   The palm (the wrist and the four knuckles) is rigid; the fingers are not. Its shape is the
//   demonstration's own: the median over its frames of MediaPipe's metric palm (world
//   landmarks), each aligned to the others by rotation (generalized Procrustes), then moved
//   toward where the frames' pixels and depths put it. Each frame fits that one shape's rotation
//   R, position T and scale s to all the frame's evidence at once:
//     sum_k rho(|pixel(T + s R P_k) - px_k|^2 / sigma_px^2)        the palm's 2D landmarks,
//                                                                   through the camera model
//   + sum_k rho(((T + s R P_k).z - depth_k)^2 / sigma_depth^2)     the depth at each of them
//   + rho(|log(R0^-1 R)|^2 / sigma_view^2)                          MediaPipe's own 3D view
//   (rho: Cauchy, for the landmark hidden by the held object, the pixel that reads the wall
//   behind, the view MediaPipe mirrored). R0 is MediaPipe's palm turned to the line of sight it
//   was seen along: the landmark model sees a crop as if it looked straight at it. The image
//   fixes the rotation about the line of sight and the perspective; the depth or the palm's
//   foreshortening its tilt; the view which of the two mirror tilts a small palm's outline allows.
//   No sigma is set: each is its evidence's scatter about the fit over this demonstration,
//   measured as a variance component (its weighted squared residuals over its redundancy,
//   re-estimated a few rounds), so a clean depth image of a large hand steers the tilt and a
//   noisy one of a small, blurred hand 1.3 m away counts for little, without a weight tuned to
//   either.
#include <array>
#include <optional>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/types.hpp"

namespace mimic {

// The palm's landmarks: the wrist and the four knuckles (MCP). Not the thumb's base (CMC, 1):
// MediaPipe moves it with the thumb (docs/hand-3d.md).
inline constexpr std::array<int, 5> kPalmLandmarks = {0, 5, 9, 13, 17};
using PalmPoints = std::array<Vec3, kPalmLandmarks.size()>;
// Where the palm frame's three landmarks (hand_features.hpp: wrist, index and pinky MCP) sit in it.
inline constexpr std::size_t kPalmWrist = 0, kPalmIndexMcp = 1, kPalmPinkyMcp = 4;

// One frame's evidence, in the camera's optical frame (x right, y down, z forward).
struct PalmObservation {
  std::array<Eigen::Vector2d, kPalmLandmarks.size()> px;            // image landmarks, pixels
  PalmPoints world;                                                 // MediaPipe's metric palm
  std::array<std::optional<double>, kPalmLandmarks.size()> depth;   // joint centre's z, metres
  Vec3 centre = Vec3::Zero();  // where the placement by depth put the world palm's centroid
  double scale = 1;            // and its scale (hand_fit)
};

struct PalmFitOptions {
  double prior_sigma = 0.5;   // rad: the start of MediaPipe's view's scatter, then measured
  // Its bounds: MediaPipe's view is not trusted to better than 2 degrees, and always picks which
  // of the two mirror tilts a small palm's outline allows (a scatter under 1 rad).
  double min_view_sigma = 0.035, max_view_sigma = 1.0;
  double robust_sigmas = 3;   // Cauchy scale, in sigmas
  int iterations = 12;        // Gauss-Newton steps per frame
  int noise_rounds = 3;       // re-estimations of the scatters
  int shape_rounds = 3;       // then of the shape
  // Floors of the measured scatters: MediaPipe's 2D landmarks are not better than half a pixel;
  // a depth camera's depth at 1 m not better than a millimetre.
  double min_pixel_sigma = 0.5, min_depth_sigma = 0.001;
};

struct PalmPose {
  Mat3 rotation = Mat3::Identity();  // the fitted palm: centre + scale * rotation * shape_k
  Vec3 centre = Vec3::Zero();
  double scale = 1;
  PalmPoints points(const PalmPoints& shape) const;
};

// The measured scatter of each evidence about the fit, over the demonstration: the image
// landmarks (pixels), the depth and MediaPipe's metric palm about the shape (metres).
struct PalmNoise {
  double pixel = 2, depth = 0.01, shape = 0.005;
  double view = 0.5;  // rad: MediaPipe's own 3D view of the palm about the fit
};

struct PalmTrack {
  PalmPoints shape;  // the demonstration's palm, centred on its centroid
  PalmNoise noise;
  std::vector<std::optional<PalmPose>> poses;  // one per observation
};

// The rotation R minimizing sum |R a_k - b_k|^2 (Kabsch; both sets centred on their centroids).
Mat3 best_rotation(const PalmPoints& a, const PalmPoints& b);
// The median palm of the observations' metric palms (generalized Procrustes), centred. Needs one.
PalmPoints palm_shape(const std::vector<PalmPoints>& palms);

// One frame's fit with given scatters; nullopt when it degenerates.
std::optional<PalmPose> fit_palm(const PalmObservation& obs, const PalmPoints& shape, const CameraModel& camera,
                                 const PalmNoise& noise, const PalmFitOptions& options = {});

// The shape, the scatters and every frame's fit. Empty poses when no frame has an observation.
PalmTrack fit_palm_track(const std::vector<std::optional<PalmObservation>>& frames, const CameraModel& camera,
                         const PalmFitOptions& options = {});

}  // namespace mimic
