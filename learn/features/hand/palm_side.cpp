#include "learn/features/hand/palm_side.hpp"

#include <numbers>

#include "core/geometry/rotation.hpp"
#include "learn/features/hand/hand_features.hpp"

namespace mimic {

double finger_side_along_hand_z(const HandTrack& track) {
  constexpr int kBent[] = {6, 8, 10, 12, 14, 16, 18, 20};  // the four fingers' PIP joints and tips
  double side = 0;
  for (const HandSample& s : track.samples) {
    if (!s.valid || !s.landmarks) continue;
    const HandJoints& p = *s.landmarks;
    const Vec3 centre = (p[landmark::wrist] + p[landmark::index_mcp] + p[landmark::pinky_mcp]) / 3;
    const Vec3 z = s.hand * Vec3::UnitZ();
    for (int k : kBent) side += z.dot(p[k] - centre);
  }
  return side;
}

bool face_back_of_hand_away_from_fingers(HandTrack& track) {
  if (!(finger_side_along_hand_z(track) > 0)) return false;
  const Quat turn = quat_x(std::numbers::pi);
  for (HandSample& s : track.samples) {
    if (!s.valid) continue;
    s.hand = (s.hand * turn).normalized();
    s.euler = euler_from_quat(s.hand);
  }
  return true;
}

}  // namespace mimic
