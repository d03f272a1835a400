// The rollout inner loop allocates nothing: every global allocation is counted while stepping.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "learn/dmp/learn_skill.hpp"
#include "learn/dmp/rollout.hpp"
#include "tests/support/smooth_demo.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace mimic;

TEST(RolloutAllocation, SteppingAllocatesNothing) {
  for (OrientationMode mode : {OrientationMode::replay, OrientationMode::dmp, OrientationMode::euler}) {
    LearnParams p;
    p.orientation = mode;
    const SkillModel model(learn_skill(fixtures::smooth_demo(), p));
    Rollout r(model);
    RolloutRequest req;
    req.start = Vec3(0.4, -0.3, 0.25);
    req.goal = Vec3(0.55, 0.2, 0.3);
    req.dt = 1e-3;
    r.reset(req);
    const long before = allocations.load();
    std::size_t n = 0;
    double checksum = 0;
    while (!r.done()) {
      checksum += r.next().position.x();
      ++n;
    }
    EXPECT_EQ(allocations.load() - before, 0) << to_string(mode);
    EXPECT_GE(n, 2001u);
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

TEST(RolloutAllocation, RolloutIntoReusesCapacity) {
  const SkillModel model(learn_skill(fixtures::smooth_demo(), {}));
  RolloutRequest req;
  req.continue_past_tau = false;
  Trajectory out;
  rollout_into(model, req, out);
  const long before = allocations.load();
  rollout_into(model, req, out);
  EXPECT_EQ(allocations.load() - before, 0);
}
