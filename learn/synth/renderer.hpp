#pragma once
// Renders a hand over a table as an RGB-D frame: sphere tracing of the hand's signed distance
// field (round cones blended into a rounded palm slab and a forearm), Lambert + ambient shading
// of a skin albedo, a grey table with a soft texture; the depth image is the exact z of the first
// hit (docs/recordings.md, "Synthesized recordings"). Square pixels: a pinhole camera.
#include "core/geometry/camera.hpp"
#include "core/image.hpp"
#include "learn/synth/articulated_hand.hpp"

namespace mimic::synth {

struct RenderedFrame {
  RgbImage color;
  DepthImage depth;  // millimetres, 0 = no data
};

// A solid box of the scene (the sponge, the cup, the walls and sloped floor of the target box).
struct SceneBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // box centre and axes, base frame
  Eigen::Vector3d half = Eigen::Vector3d::Constant(0.01);   // half extents, metres
  Eigen::Vector3d colour = Eigen::Vector3d::Constant(0.8);  // albedo, 0..1
};

// `camera_to_base` maps camera coordinates (x right, y down, z forward) to the base frame, whose
// table is the plane z = 0. `threads` splits the rows.
RenderedFrame render(const HandGeometry& hand, const PinholeCamera& camera, const Eigen::Isometry3d& camera_to_base,
                     int threads = 1, const std::vector<SceneBox>& objects = {});

// Signed distance (metres) from p (base frame) to the hand's surface. Exposed for tests.
double hand_distance(const HandGeometry& hand, const Eigen::Vector3d& p);

}  // namespace mimic::synth
