#pragma once
// The hand in 3D from one frame: MediaPipe's metric hand shape (its world landmarks: metres,
// camera axes, origin near the hand's centre) placed where the depth image says the hand is
// (docs/hand-3d.md).
//   1. The depth at each landmark's pixel (the skin) votes for the depth of the hand's origin:
//      d_i + below_skin(i) - s W_i.z.
//   2. Votes within `agree_tolerance` of each other form groups (their median the group's depth):
//      the hand, and often the wall behind it (a pixel just off a small hand, or depth registered
//      a few pixels off colour) or the held object.
//   3. For each group, the position (x, y) and a scale s are fit by least squares so that
//      T + s W_i lies on the ray through each landmark's pixel. The largest group whose scale is
//      within scale_tolerance of the hand's expected scale wins (a person's hand keeps its size:
//      a group on the wall 60 cm behind makes the hand 40 % too large); with no expectation yet,
//      the largest group.
//   4. Each joint keeps its own measured depth where that lies on the placed hand; elsewhere the
//      shape's.
// Without world landmarks (2D landmarks given by a recording) the largest group wins, each
// agreeing landmark keeps its own depth and the others take the group's.
#include <array>
#include <optional>

#include "core/geometry/types.hpp"
#include "core/geometry/camera.hpp"
#include "learn/features/hand/depth_lookup.hpp"

namespace mimic {

// One frame's followed hand, as the landmarker (or the recording) gave it.
struct HandObservation {
  std::array<Eigen::Vector2d, 21> px;         // pixels, x right, y down
  std::optional<std::array<Vec3, 21>> world;  // metres, camera axes, hand-centred
};

struct HandFitOptions {
  // Small windows: a hand 50 px across has landmarks 5-10 px apart.
  DepthLookupOptions depth{3, 9, 0.25, 0.5};
  double agree_tolerance = 0.025;  // metres between two votes that agree
  int min_agreeing = 3;            // landmarks; fewer: the frame has no usable depth
  double scale_tolerance = 0.2;    // of the expected scale, for a group to count as the hand
  // A landmark whose depth lies this close to where the placed shape puts its joint keeps its own
  // depth (MediaPipe's shape of a curled finger can be 5 cm off; the wall behind is further).
  double on_hand_tolerance = 0.10;
};

// The skin depth (metres) the image gives at each landmark's pixel; nullopt where it has none.
using SkinDepths = std::array<std::optional<double>, 21>;
SkinDepths skin_depths(const HandObservation& hand, const DepthImageView& depth, const HandFitOptions& options = {});

struct HandFit {
  std::array<Vec3, 21> joints;  // joint centres, camera optical frame (x right, y down, z forward)
  Vec3 visible_wrist;           // the skin over the wrist joint, optical frame
  Vec3 origin = Vec3::Zero();   // where the metric shape's origin was placed, optical frame
  double scale = 1;             // image size at the fitted depth / MediaPipe's metric size
  int agreed = 0;               // landmarks whose depth agreed with the fit
};

// How deep a landmark's joint centre lies below the skin the camera sees (metres: half the
// wrist's 4 cm thickness, a finger's radius at each joint; docs/hand-3d.md).
double below_skin(int landmark);

// Nullopt when no group of at least min_agreeing landmarks has depths that agree.
std::optional<HandFit> fit_hand(const HandObservation& hand, const SkinDepths& skin, const CameraModel& camera,
                                const HandFitOptions& options = {},
                                std::optional<double> expected_scale = std::nullopt);

}  // namespace mimic
