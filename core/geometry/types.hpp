#pragma once
// Basic geometric types shared by every module.
//
// Quaternions are Eigen::Quaterniond in memory, but on every wire, file and API they are written
// and read in (w, x, y, z) order: the paper defines them so, and its printed product uses the
// (x, y, z, w) order only by accident (docs/paper-fidelity.md). Use to_wxyz/from_wxyz at the edges.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace mimic {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

inline std::array<double, 4> to_wxyz(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline Quat from_wxyz(const std::array<double, 4>& a) { return Quat(a[0], a[1], a[2], a[3]); }

}  // namespace mimic
