// The detour (learn/avoidance/detour.hpp): a deformation that is zero outside its support with
// its first two derivatives (and its jerk: the C3 smoothstep), full over its plateau, whose
// derivatives are the ones apply_detours adds to the samples' velocity and acceleration, and
// which, in phase time, gives a rollout made slower by a factor the same path; equal to another
// only when every member is.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "learn/avoidance/detour.hpp"

namespace mimic::avoidance {
namespace {

Detour example() {
  Detour d;
  d.begin = 0.2, d.full = 0.35, d.held = 0.5, d.end = 0.8;
  d.offset = Vec3(0, 0.01, 0.07);
  return d;
}

TEST(Detour, ZeroOutsideItsSupportFullOverItsPlateau) {
  const Detour d = example();
  for (const double u : {0.0, 0.1, 0.2, 0.8, 0.9, 1.0}) {
    const DetourWeight w = detour_weight(d, u);
    EXPECT_EQ(w.w, 0) << u;
    EXPECT_EQ(w.dw, 0) << u;
    EXPECT_EQ(w.ddw, 0) << u;
  }
  for (const double u : {0.35, 0.4, 0.5}) EXPECT_DOUBLE_EQ(detour_weight(d, u).w, 1) << u;
  for (double u = 0.2; u <= 0.8; u += 0.01) {
    EXPECT_GE(detour_weight(d, u).w, 0);
    EXPECT_LE(detour_weight(d, u).w, 1);
  }
}

// Its derivatives are its weight's (central differences), and they and the jerk (the second
// derivative's difference) tend to zero at each end of each ramp: no step in the path's
// velocity, acceleration or jerk.
TEST(Detour, IsSmoothToItsJerk) {
  const Detour d = example();
  const double h = 1e-5;
  for (double u = 0.201; u < 0.8; u += 0.007) {
    const DetourWeight w = detour_weight(d, u);
    EXPECT_NEAR(w.dw, (detour_weight(d, u + h).w - detour_weight(d, u - h).w) / (2 * h), 1e-4) << u;
    EXPECT_NEAR(w.ddw, (detour_weight(d, u + h).dw - detour_weight(d, u - h).dw) / (2 * h), 1e-2) << u;
  }
  // Toward each end of each ramp the velocity falls as the distance cubed, the acceleration as
  // its square and the jerk as the distance itself (a C2 bump's jerk would not fall at all).
  const auto jerk = [&](double u) { return (detour_weight(d, u + h).ddw - detour_weight(d, u - h).ddw) / (2 * h); };
  for (const double edge : {d.begin, d.full, d.held, d.end}) {
    for (const double side : {-1.0, 1.0}) {
      const double far = edge + side * 1e-2, near = edge + side * 1e-3;
      EXPECT_LE(std::abs(detour_weight(d, near).dw), 2e-3 * std::abs(detour_weight(d, far).dw) + 1e-12) << edge << " " << side;
      EXPECT_LE(std::abs(detour_weight(d, near).ddw), 2e-2 * std::abs(detour_weight(d, far).ddw) + 1e-9) << edge << " " << side;
      EXPECT_LE(std::abs(jerk(near)), 0.2 * std::abs(jerk(far)) + 1e-6) << edge << " " << side;
    }
  }
}

Trajectory line(double tau, double dt) {
  Trajectory t;
  for (double time = 0; time <= tau + 1e-12; time += dt) {
    TrajectorySample s;
    s.t = time;
    s.position = Vec3(time / tau, 0, 0.2);
    s.velocity = Vec3(1 / tau, 0, 0);
    t.samples.push_back(s);
  }
  return t;
}

TEST(Detour, AddsItsOffsetAndDerivativesInPhaseTime) {
  const Detour d = example();
  for (const double tau : {4.0, 6.0}) {  // the same movement 1.5x slower
    Trajectory t = line(tau, 0.01);
    const Trajectory before = t;
    apply_detours(t, {d}, tau);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double u = before.samples[i].t / tau;
      const DetourWeight w = detour_weight(d, u);
      EXPECT_TRUE(t.samples[i].position.isApprox(before.samples[i].position + w.w * d.offset)) << i;
      EXPECT_TRUE(t.samples[i].velocity.isApprox(before.samples[i].velocity + w.dw / tau * d.offset, 1e-12)) << i;
      EXPECT_TRUE((t.samples[i].acceleration - w.ddw / (tau * tau) * d.offset).norm() < 1e-12) << i;
      if (u <= d.begin || u >= d.end) {
        EXPECT_EQ(t.samples[i].position, before.samples[i].position) << i;
      }
    }
    EXPECT_EQ(t.samples.front().position, before.samples.front().position);
    EXPECT_EQ(t.samples.back().position, before.samples.back().position);
    // At the plateau's middle, the full offset at either speed.
    const std::size_t mid = static_cast<std::size_t>(0.425 * tau / 0.01 + 0.5);
    EXPECT_TRUE(t.samples[mid].position.isApprox(before.samples[mid].position + d.offset));
  }
}

// Equal only when every member is, to the last bit: planning skips a search's detours when they
// are the last ones again (plan/limited_rollout.cpp), and tries any that differ at all.
TEST(Detour, EqualOnlyWhenEveryMemberIs) {
  const Detour d = example();
  EXPECT_EQ(d, example());
  EXPECT_EQ(std::vector<Detour>({d, d}), std::vector<Detour>({example(), example()}));
  const auto nudged = [&](auto change) {
    Detour e = d;
    change(e);
    return e;
  };
  EXPECT_NE(d, nudged([](Detour& e) { e.begin = std::nextafter(e.begin, 1.0); }));
  EXPECT_NE(d, nudged([](Detour& e) { e.full = std::nextafter(e.full, 1.0); }));
  EXPECT_NE(d, nudged([](Detour& e) { e.held = std::nextafter(e.held, 1.0); }));
  EXPECT_NE(d, nudged([](Detour& e) { e.end = std::nextafter(e.end, 1.0); }));
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_NE(d, nudged([&](Detour& e) { e.offset[axis] = std::nextafter(e.offset[axis], 1.0); })) << axis;
  EXPECT_NE(d, nudged([](Detour& e) { e.obstacle = 1; }));
  EXPECT_NE(std::vector<Detour>({d}), std::vector<Detour>({d, d}));  // another count
  EXPECT_NE(std::vector<Detour>{}, std::vector<Detour>({d}));
}

}  // namespace
}  // namespace mimic::avoidance
