#include <gtest/gtest.h>

#include "core/geometry/rotation.hpp"
#include "learn/features/hand/hand_features.hpp"
#include "learn/features/hand/palm_side.hpp"

using namespace mimic;

namespace {

// A right hand held flat above a table, fingers along +x, the thumb's side +y, the fingers bent
// down towards the palm by `bend` (metres below the palm at the tips); turned by `r` about the wrist.
HandJoints right_hand_palm_down(double bend, const Quat& r = Quat::Identity()) {
  HandJoints p;
  p.fill(Vec3::Zero());
  p[landmark::thumb_tip] = {0.06, 0.07, -0.01};
  for (int f = 0; f < 4; ++f) {
    const double y = 0.03 - 0.02 * f;  // index (f = 0) on the thumb's side, little finger at -y
    const int mcp = landmark::index_mcp + 4 * f;
    p[mcp] = {0.09, y, 0};
    p[mcp + 1] = {0.13, y, -0.3 * bend};
    p[mcp + 2] = {0.15, y, -0.7 * bend};
    p[mcp + 3] = {0.16, y, -bend};
  }
  for (Vec3& v : p) v = r * v;
  return p;
}

HandJoints mirrored(HandJoints p) {  // the same hand's mirror image: a left hand, palm down
  for (Vec3& v : p) v.y() = -v.y();
  return p;
}

HandTrack track_of(const std::vector<HandJoints>& hands) {
  HandTrack t;
  for (std::size_t i = 0; i < hands.size(); ++i) {
    HandSample s;
    s.t = 0.1 * static_cast<double>(i);
    s.valid = true;
    s.landmarks = hands[i];
    s.hand = *palm_orientation(hands[i]);
    s.euler = euler_from_quat(s.hand);
    t.samples.push_back(s);
  }
  return t;
}

Vec3 approach(const HandSample& s) { return s.gripper() * Vec3::UnitX(); }

}  // namespace

TEST(PalmSide, ARightHandFromAboveIsKeptAndApproachesDown) {
  HandTrack t = track_of({right_hand_palm_down(0.01), right_hand_palm_down(0.04)});
  EXPECT_LT(finger_side_along_hand_z(t), 0);
  EXPECT_FALSE(face_back_of_hand_away_from_fingers(t));
  for (const HandSample& s : t.samples) EXPECT_LT(approach(s).z(), -0.99);
}

TEST(PalmSide, ItsMirrorImageIsTurnedToApproachDownToo) {
  // A left hand (or a right one MediaPipe labelled as its mirror image): the palm frame's z comes
  // out of the palm, so its gripper would approach from below until turned.
  const Quat tilt(Eigen::AngleAxisd(0.4, Vec3(1, 2, 0).normalized()));
  HandTrack t = track_of({mirrored(right_hand_palm_down(0.03, tilt)), mirrored(right_hand_palm_down(0.05, tilt))});
  for (const HandSample& s : t.samples) EXPECT_GT(approach(s).z(), 0.5);
  const std::vector<Vec3> forward_before = {t.samples[0].hand * Vec3::UnitX(), t.samples[1].hand * Vec3::UnitX()};
  EXPECT_TRUE(face_back_of_hand_away_from_fingers(t));
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const HandSample& s = t.samples[i];
    EXPECT_LT(approach(s).z(), -0.5);
    EXPECT_TRUE((s.hand * Vec3::UnitX()).isApprox(forward_before[i], 1e-12));  // the fingers' direction kept
    EXPECT_TRUE(quat_from_euler(s.euler).isApprox(s.hand, 1e-9) || quat_from_euler(s.euler).coeffs().isApprox(-s.hand.coeffs(), 1e-9));
  }
  EXPECT_LT(finger_side_along_hand_z(t), 0);  // and once turned, it stays
  EXPECT_FALSE(face_back_of_hand_away_from_fingers(t));
}

TEST(PalmSide, TheTrackDecidesNotOneFrame) {
  // One open frame whose fingers a few millimetres off read the other way is outvoted by the
  // bent ones: the whole track turns together or not at all.
  HandJoints open = right_hand_palm_down(-0.003);
  HandTrack t = track_of({open, right_hand_palm_down(0.04), right_hand_palm_down(0.05)});
  EXPECT_FALSE(face_back_of_hand_away_from_fingers(t));
}
