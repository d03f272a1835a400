#pragma once
// Depth aligned to colour, as librealsense does it (docs/recordings.md): each depth
// pixel's footprint (u +- 0.5, v +- 0.5) is deprojected with the depth intrinsics, moved into
// the colour camera (p_color = R p_depth + t) and projected with the colour intrinsics; where
// footprints overlap the nearer depth wins, and colour pixels nothing maps to stay 0 (no data).
// Pixel coordinates here are librealsense's: pixel i's centre at i.
#include <Eigen/Geometry>

#include "core/geometry/camera.hpp"
#include "learn/recording/recording.hpp"

namespace mimic::recording {

DepthImage align_depth_to_color(const DepthImage& depth, const PinholeCamera& depth_camera,
                                const PinholeCamera& color_camera, const Eigen::Isometry3d& depth_to_color,
                                double metres_per_unit);

}  // namespace mimic::recording
