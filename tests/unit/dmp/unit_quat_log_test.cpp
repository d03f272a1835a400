// The rollout's fast quaternion log (learn/dmp/unit_quat_log.hpp) against the definition,
// atan2(|v|, w) / |v| * v, over every angle (both of its branches and the boundary between
// them), both signs of w, and lengths off unit by more than a rollout's rounding drift.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "learn/dmp/unit_quat_log.hpp"

using namespace mimic;

namespace {

Vec3 log_by_definition(const Quat& q) {
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  const Vec3 v = sign * q.vec();
  const double n = v.norm();
  return n == 0 ? v : Vec3(std::atan2(n, sign * q.w()) / n * v);
}

}  // namespace

TEST(UnitQuatLog, MatchesTheDefinitionToAFewUlpAtEveryAngle) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> half_angle(0, std::numbers::pi / 2), length(1 - 1e-9, 1 + 1e-9);
  const double boundary = std::atan(0.66);  // where the rational branch hands over to atan2
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const Vec3 axis = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    // A quarter of the angles crowd the branch boundary, a quarter are tiny.
    const double a = i % 4 == 0   ? boundary * (1 + 1e-6 * normal(rng))
                     : i % 4 == 1 ? 1e-6 * std::abs(normal(rng))
                                  : half_angle(rng);
    const double scale = length(rng) * (i % 2 ? 1 : -1);  // -q is the same rotation
    const Quat q(scale * std::cos(a), scale * std::sin(a) * axis.x(), scale * std::sin(a) * axis.y(),
                 scale * std::sin(a) * axis.z());
    const Vec3 expected = log_by_definition(q);
    const double error = (unit_quat_log(q) - expected).norm() / std::max(expected.norm(), 1e-300);
    worst = std::max(worst, error);
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(UnitQuatLog, IdentityAndNearIdentity) {
  EXPECT_EQ(unit_quat_log(Quat::Identity()), Vec3::Zero());
  EXPECT_EQ(unit_quat_log(Quat(-1, 0, 0, 0)), Vec3::Zero());
  const Quat tiny(1, 1e-14, -2e-14, 0);
  EXPECT_NEAR((unit_quat_log(tiny) - Vec3(1e-14, -2e-14, 0)).norm(), 0, 1e-28);
}

TEST(UnitQuatLog, AHalfTurnGivesHalfPiAboutItsAxis) {
  const Quat half_turn(0, 0, 0, 1);  // 180 degrees about z: the half angle is pi / 2
  EXPECT_NEAR((unit_quat_log(half_turn) - Vec3(0, 0, std::numbers::pi / 2)).norm(), 0, 1e-15);
}
