#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "learn/features/hand/hand_features.hpp"

using namespace mimic;
constexpr double kPi = std::numbers::pi;

namespace {
// A right hand lying flat, fingers along +x: wrist at the origin, thumb toward +y.
Landmarks3D flat_right_hand() {
  Landmarks3D p;
  for (auto& v : p) v = Vec3::Zero();
  p[landmark::wrist] = Vec3(0, 0, 0);
  p[landmark::thumb_tip] = Vec3(0.08, 0.06, 0);
  p[landmark::index_tip] = Vec3(0.08, -0.01, 0);
  p[landmark::index_mcp] = Vec3(0.09, 0.02, 0);
  p[landmark::pinky_mcp] = Vec3(0.08, -0.05, 0);
  return p;
}
Landmarks3D transformed(const Landmarks3D& p, const Quat& r, const Vec3& shift) {
  Landmarks3D out;
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = r * p[i] + shift;
  return out;
}
}  // namespace

TEST(HandFeatures, PaperFormulaOnHandComputedPoints) {
  Landmarks3D p = flat_right_hand();
  p[landmark::thumb_tip] = Vec3(0.05, 0.04, 0.10);
  p[landmark::index_tip] = Vec3(0.07, 0.01, 0.12);
  p[landmark::wrist] = Vec3(0.00, 0.00, 0.13);
  const EulerYpr e = paper_orientation(p);
  EXPECT_NEAR(e.yaw, std::atan((0.07 - 0.05) / (0.04 - 0.01)), 1e-12);
  EXPECT_NEAR(e.pitch, std::atan((0.13 - 0.10) / (0.05 - 0.00)), 1e-12);
  EXPECT_NEAR(e.roll, std::atan((0.10 - 0.12) / (0.04 - 0.01)), 1e-12);  // the print's sign negated
}

TEST(HandFeatures, PaperFormulaFollowsTrueRotationsAboutEachAxis) {
  // The flat right hand turned by a known rotation about one axis: each of the paper's angles
  // reads its own rotation exactly (the print's roll read -r here). A roll also leaks into the
  // pitch through the thumb tip's offset from the hand's x axis, by the stated amount.
  const Landmarks3D flat = flat_right_hand();
  for (double a : {-0.6, -0.3, 0.2, 0.5}) {
    const EulerYpr yaw = paper_orientation(transformed(flat, quat_z(a), Vec3(0.3, 0.1, 0.2)));
    EXPECT_NEAR(yaw.yaw, a, 1e-12);
    EXPECT_NEAR(yaw.pitch, 0, 1e-12);
    EXPECT_NEAR(yaw.roll, 0, 1e-12);
    const EulerYpr pitch = paper_orientation(transformed(flat, quat_from_euler({0, a, 0}), Vec3::Zero()));
    EXPECT_NEAR(pitch.pitch, a, 1e-12);
    EXPECT_NEAR(pitch.yaw, 0, 1e-12);
    EXPECT_NEAR(pitch.roll, 0, 1e-12);
    const EulerYpr roll = paper_orientation(transformed(flat, quat_from_euler({0, 0, a}), Vec3::Zero()));
    EXPECT_NEAR(roll.roll, a, 1e-12);
    EXPECT_NEAR(roll.yaw, 0, 1e-12);
    const Vec3 t = flat[landmark::thumb_tip] - flat[landmark::wrist];
    EXPECT_NEAR(roll.pitch, std::atan(-t.y() * std::sin(a) / t.x()), 1e-12);
  }
  // Combined, the paper's formula is approximate; the palm frame is exact (relative to the flat
  // hand's frame, whatever the landmark layout).
  const Quat r = quat_from_euler({0.7, 0.3, 0.2});
  const Quat paper = quat_from_euler(paper_orientation(transformed(flat, r, Vec3::Zero())));
  EXPECT_LT(angular_distance(paper, r), 0.25);  // 11.5 deg, measured; the print's roll: 26 deg
  const Quat palm0 = *palm_orientation(flat), palm = *palm_orientation(transformed(flat, r, Vec3::Zero()));
  EXPECT_NEAR(angular_distance(palm * palm0.conjugate(), r), 0, 1e-12);
}

TEST(HandFeatures, Atan2HandlesQuadrantsAndZeroDenominators) {
  Landmarks3D p = flat_right_hand();
  // Thumb and index tips at the same y: atan would divide by zero; atan2 gives +-90 deg.
  p[landmark::thumb_tip] = Vec3(0.05, 0.02, 0);
  p[landmark::index_tip] = Vec3(0.08, 0.02, 0);
  EXPECT_NEAR(paper_orientation(p).yaw, kPi / 2, 1e-12);
  // The hand turned around (thumb on -y): yaw near 180 deg, not near 0 as atan would say.
  const Landmarks3D turned = transformed(flat_right_hand(), quat_z(kPi * 0.95), Vec3::Zero());
  EXPECT_NEAR(std::abs(paper_orientation(turned).yaw), kPi * 0.95, 1e-9);
}

TEST(HandFeatures, FlatHandGivesZeroAnglesAndIdentityPalmFrame) {
  const Landmarks3D p = flat_right_hand();
  const EulerYpr e = paper_orientation(p);
  EXPECT_NEAR(e.yaw, std::atan2(0.08 - 0.08, 0.07), 1e-12);
  EXPECT_NEAR(e.pitch, 0, 1e-12);
  EXPECT_NEAR(e.roll, 0, 1e-12);
  const auto q = palm_orientation(p);
  ASSERT_TRUE(q);
  // Forward is toward the MCP midpoint (0.085, -0.015): a small yaw, no tilt.
  const EulerYpr pe = euler_from_quat(*q);
  EXPECT_NEAR(pe.yaw, std::atan2(-0.015, 0.085), 1e-12);
  EXPECT_NEAR(pe.pitch, 0, 1e-12);
  EXPECT_NEAR(pe.roll, 0, 1e-12);
}

TEST(HandFeatures, PalmFrameFollowsRigidMotion) {
  const Landmarks3D p = flat_right_hand();
  const Quat r = quat_from_euler({0.4, -0.3, 0.8});
  const auto q0 = palm_orientation(p);
  const auto q1 = palm_orientation(transformed(p, r, Vec3(0.3, -0.2, 0.5)));
  ASSERT_TRUE(q0 && q1);
  EXPECT_NEAR(angular_distance(*q1, r * *q0), 0, 1e-9);
  Landmarks3D degenerate = p;
  degenerate[landmark::index_mcp] = degenerate[landmark::pinky_mcp];
  EXPECT_FALSE(palm_orientation(degenerate));
}

TEST(HandFeatures, ThumbIndexDistanceAndGraspThreshold) {
  Landmarks3D p = flat_right_hand();
  EXPECT_NEAR(thumb_index_distance(p), 0.07, 1e-12);
  GraspDetector g(0.10);
  EXPECT_TRUE(g.update(0.07));
  EXPECT_FALSE(g.update(0.11));
  EXPECT_FALSE(g.update(0.10));  // "closed when smaller"
}

TEST(HandFeatures, GraspHysteresis) {
  GraspDetector g(0.05, 0.08);
  EXPECT_FALSE(g.update(0.06));
  EXPECT_TRUE(g.update(0.04));
  EXPECT_TRUE(g.update(0.07));  // between the thresholds: stays closed
  EXPECT_FALSE(g.update(0.09));
  EXPECT_FALSE(g.update(0.07));  // and stays open
}

TEST(HandFeatures, SampleCarriesTheEulerAnglesOfItsHand) {
  const HandSample s = hand_sample(0.5, flat_right_hand(), OrientationFeature::paper);
  EXPECT_TRUE(s.valid);
  EXPECT_NEAR(angular_distance(quat_from_euler(s.euler), s.hand), 0, 1e-12);
  EXPECT_NEAR(s.thumb_index, 0.07, 1e-12);
  EXPECT_EQ(s.wrist, Vec3::Zero());
}

namespace {
// A right hand whose four fingers have every joint flexed by `phi` (radians), in the plane of each
// finger, bones of a real hand's lengths (metres), scaled by `scale`.
Landmarks3D flexed_hand(double phi, double scale = 1) {
  Landmarks3D p;
  for (auto& v : p) v = Vec3::Zero();
  const double metacarpal[4] = {0.086, 0.090, 0.085, 0.076}, lateral[4] = {0.025, 0.005, -0.015, -0.033};
  const double phalanx[4][3] = {{0.039, 0.023, 0.020}, {0.044, 0.027, 0.021}, {0.040, 0.025, 0.020}, {0.032, 0.019, 0.018}};
  for (int f = 0; f < 4; ++f) {
    const Vec3 mcp(std::sqrt(metacarpal[f] * metacarpal[f] - lateral[f] * lateral[f]), lateral[f], 0);
    const Vec3 along = mcp.normalized();
    Vec3 at = mcp;
    p[landmark::index_mcp + 4 * f] = scale * at;
    for (int k = 0; k < 3; ++k) {
      const double a = (k + 1) * phi;
      at += phalanx[f][k] * (std::cos(a) * along - std::sin(a) * Vec3::UnitZ());
      p[landmark::index_mcp + 4 * f + k + 1] = scale * at;
    }
  }
  return p;
}
}  // namespace

TEST(HandFeatures, HandOpeningReadsTheFingersMeanJointFlexion) {
  // Straight: a finger's reach is flat in its flexion there (L - c phi^2), so a rounding of the
  // lengths (1e-16) moves the flexion found by sqrt of it, ~1e-8: the tolerance is that, not 1e-9.
  EXPECT_NEAR(hand_opening(flexed_hand(0)), 1, 1e-7);
  for (double deg : {10.0, 30.0, 45.0, 70.0}) {
    const double phi = deg * kPi / 180;
    EXPECT_NEAR(hand_opening(flexed_hand(phi)), 1 - deg / 90, 1e-9) << deg;  // linear in the joint angles
    // The hand's size drops out; so do where it is and how it is turned.
    EXPECT_NEAR(hand_opening(transformed(flexed_hand(phi, 0.8), Quat(Eigen::AngleAxisd(1, Vec3(1, 2, 3).normalized())),
                                         Vec3(0.4, -0.2, 1.1))),
                1 - deg / 90, 1e-9);
  }
  EXPECT_NEAR(hand_opening(flexed_hand(kPi / 2)), 0, 1e-9);
  Landmarks3D curled = flexed_hand(0);
  for (int f = 0; f < 4; ++f) curled[landmark::index_tip + 4 * f] = curled[landmark::wrist];  // tips on the wrist
  EXPECT_DOUBLE_EQ(hand_opening(curled), 0);  // beyond 90 degrees a joint reads 90
}
