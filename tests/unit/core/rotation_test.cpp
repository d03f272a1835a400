// Conventions of core/geometry/rotation: pinned against values computed by hand from the paper's formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/geometry/rotation.hpp"

using namespace mimic;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

namespace {
void expect_quat(const Quat& q, double w, double x, double y, double z, double tol = 1e-12) {
  EXPECT_NEAR(q.w(), w, tol);
  EXPECT_NEAR(q.x(), x, tol);
  EXPECT_NEAR(q.y(), y, tol);
  EXPECT_NEAR(q.z(), z, tol);
}
}  // namespace

TEST(Rotation, EulerFormulaMatchesThePapersExpandedTerms) {
  // yaw 40 deg, pitch 50 deg, roll 10 deg: the expanded formula term by term.
  const double f = 10 * kDeg / 2, t = 50 * kDeg / 2, p = 40 * kDeg / 2;
  using std::cos, std::sin;
  const Quat q = quat_from_euler({40 * kDeg, 50 * kDeg, 10 * kDeg});
  expect_quat(q, cos(f) * cos(t) * cos(p) + sin(f) * sin(t) * sin(p),
              sin(f) * cos(t) * cos(p) - cos(f) * sin(t) * sin(p),
              cos(f) * sin(t) * cos(p) + sin(f) * cos(t) * sin(p),
              cos(f) * cos(t) * sin(p) - sin(f) * sin(t) * cos(p));
  // Hand-computed numbers for the same angles.
  expect_quat(q, 0.8610077875, -0.0697676723, 0.4226362042, 0.2741836987, 1e-9);
}

TEST(Rotation, EulerIsZYXProductNotThePrintedXYZProduct) {
  const EulerYpr e{0.7, -0.4, 1.1};
  const Quat zyx = quat_z(e.yaw) * quat_y(e.pitch) * quat_x(e.roll);
  const Quat xyz = quat_x(e.roll) * quat_y(e.pitch) * quat_z(e.yaw);
  const Quat q = quat_from_euler(e);
  EXPECT_NEAR(std::abs(q.dot(zyx)), 1.0, 1e-12);
  EXPECT_LT(std::abs(q.dot(xyz)), 0.99);  // the printed product order is a different rotation
}

TEST(Rotation, EulerRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> a(-kPi, kPi), b(-kPi / 2 + 0.01, kPi / 2 - 0.01);
  for (int i = 0; i < 1000; ++i) {
    const EulerYpr e{a(rng), b(rng), a(rng)};
    const EulerYpr back = euler_from_quat(quat_from_euler(e));
    EXPECT_NEAR(back.yaw, e.yaw, 1e-9);
    EXPECT_NEAR(back.pitch, e.pitch, 1e-9);
    EXPECT_NEAR(back.roll, e.roll, 1e-9);
  }
}

TEST(Rotation, GripperIsHandTimesQuarterTurnAboutOwnY) {
  // A flat hand (identity) gives the rotation of pi/2 about Y: (cos 45, 0, sin 45, 0).
  expect_quat(gripper_from_hand(Quat::Identity()), std::sqrt(0.5), 0, std::sqrt(0.5), 0);
  // Right multiplication: about the hand's own Y axis, so a yawed hand keeps its yaw.
  const Quat hand = quat_z(30 * kDeg);
  const Quat g = gripper_from_hand(hand);
  EXPECT_NEAR(std::abs(g.dot(hand * quat_y(kPi / 2))), 1, 1e-12);
  EXPECT_LT(std::abs(g.dot(quat_y(kPi / 2) * hand)), 0.999);
  // The gripper's z axis is turned onto the hand's forward (x) axis.
  const Vec3 approach = gripper_from_hand(Quat::Identity()) * Vec3::UnitZ();
  EXPECT_NEAR(approach.x(), 1, 1e-12);
  EXPECT_NEAR(approach.z(), 0, 1e-12);
}

TEST(Rotation, LogExpInverseAndShortWay) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 1000; ++i) {
    Quat q(n(rng), n(rng), n(rng), n(rng));
    q.normalize();
    const Quat back = quat_exp(quat_log(q));
    EXPECT_NEAR(std::abs(back.dot(q)), 1, 1e-12);
    EXPECT_LE(quat_log(q).norm(), kPi / 2 + 1e-12);  // |log| = angle / 2 <= pi / 2
  }
  // A rotation of 90 deg about z: log = (0, 0, pi/4).
  const Vec3 l = quat_log(quat_z(kPi / 2));
  EXPECT_NEAR(l.z(), kPi / 4, 1e-12);
  EXPECT_NEAR(quat_log(Quat::Identity()).norm(), 0, 1e-15);
  EXPECT_NEAR(angular_distance(quat_x(0.3), quat_x(-0.2)), 0.5, 1e-12);
}

TEST(Rotation, SlerpEndpointsMidpointAndShortArc) {
  const Quat a = quat_z(0), b = quat_z(kPi / 2);
  expect_quat(slerp(a, b, 0), 1, 0, 0, 0);
  EXPECT_NEAR(std::abs(slerp(a, b, 1).dot(b)), 1, 1e-12);
  EXPECT_NEAR(std::abs(slerp(a, b, 0.5).dot(quat_z(kPi / 4))), 1, 1e-12);
  // -b is the same rotation: slerp takes the short way either way.
  Quat nb = b;
  nb.coeffs() = -nb.coeffs();
  EXPECT_NEAR(std::abs(slerp(a, nb, 0.5).dot(quat_z(kPi / 4))), 1, 1e-12);
}

TEST(Rotation, UnwrapRemovesTwoPiJumps) {
  std::vector<double> a = {3.0, -3.0, -2.9, 3.1, 0.0};
  unwrap_angles(a);
  EXPECT_NEAR(a[1], -3.0 + 2 * kPi, 1e-12);
  EXPECT_NEAR(a[2], -2.9 + 2 * kPi, 1e-12);
  EXPECT_NEAR(a[3], 3.1, 1e-12);
  for (std::size_t i = 1; i < a.size(); ++i) EXPECT_LT(std::abs(a[i] - a[i - 1]), kPi);
}

TEST(Rotation, WireOrderIsWxyz) {
  const Quat q(0.1, 0.2, 0.3, 0.4);
  const auto a = to_wxyz(q);
  EXPECT_EQ(a[0], 0.1);
  EXPECT_EQ(a[3], 0.4);
  EXPECT_EQ(from_wxyz(a).x(), 0.2);
}
