// Randomized property tests of trajectories within the Panda's limits (as ruckig tests its
// generator): random skills (demonstrations synthesized with random transports, lifts, turns of
// the hand, rates, durations and sensor noise, in each orientation mode) x random start/goal
// pairs in the Panda's workspace x random durations (many too fast) and sample spacings. Every
// trajectory served is checked by a reference written here, at every 1 kHz sample: every limit
// of robot/panda.limits.json (the tool's velocity, acceleration, jerk; along the joint path solved
// at every sample, each joint's range, velocity, acceleration, jerk, torque and torque rate),
// continuity (no step larger than its limit allows in a millisecond), never shorter than asked;
// and a refusal is one a robot would need (out of reach, a joint past its range), never a lost
// trajectory a slower timing would have cured.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/geometry/rotation.hpp"
#include "learn/dmp/learn_skill.hpp"
#include "plan/limited_rollout.hpp"
#include "robot/path_ik.hpp"

namespace mimic::plan {
namespace {

using robot::JointVector;
constexpr double deg = std::numbers::pi / 180;
const robot::Robot& panda() { return robot::Robot::panda(); }

// A random pick-and-place demonstration: a minimum-jerk transport with a lift, the hand turning
// (yaw, pitch, roll) by random smooth amounts about pointing down, the gripper closed over a
// random middle stretch, sampled at `rate` with the noise of a camera's track.
Demonstration random_demo(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  // (At least 31 samples: the default 30 basis functions need them.)
  const double rate = std::vector<double>{10, 15, 30}[rng() % 3], duration = in(std::max(1.5, 31 / rate), 5);
  const Vec3 from(in(0.3, 0.6), in(-0.35, -0.1), in(0.15, 0.3)), to(in(0.3, 0.6), in(0.1, 0.35), in(0.15, 0.3));
  const double lift = in(0, 0.15), yaw0 = in(-60, 60) * deg, yaw1 = in(-60, 60) * deg;
  const double pitch = in(-25, 25) * deg, roll = in(-20, 20) * deg, close = in(0.15, 0.35), open = in(0.6, 0.9);
  const double noise_p = in(0, 1e-3), noise_q = in(0, 0.5) * deg;
  std::normal_distribution<double> n(0, 1);
  Demonstration d;
  const int samples = static_cast<int>(std::lround(duration * rate)) + 1;
  for (int i = 0; i < samples; ++i) {
    const double t = duration * i / (samples - 1), s = t / duration;
    const double mj = s * s * s * (10 - 15 * s + 6 * s * s), bump = std::pow(std::sin(std::numbers::pi * s), 2);
    d.t.push_back(t);
    d.position.push_back(from + mj * (to - from) + Vec3(0, 0, lift * bump) + noise_p * Vec3(n(rng), n(rng), n(rng)));
    const Quat hand = quat_from_euler({yaw0 + (yaw1 - yaw0) * mj + noise_q * n(rng), pitch * bump + noise_q * n(rng),
                                       roll * bump + noise_q * n(rng)});
    d.orientation.push_back(gripper_from_hand(hand));
    d.grip.push_back(s > close && s < open ? 1 : 0);
  }
  return d;
}

// The reference: every limit at every sample of a 1 kHz trajectory, by differences of what it
// serves and of its joint path solved at every sample; the worst ratio to its limit and which.
struct Worst {
  double ratio = 0, t = 0;
  std::string what;
  double now = 0;  // the time of the sample being seen
  void see(double value, double limit, const std::string& name) {
    if (value / limit > ratio) {
      ratio = value / limit;
      what = name;
      t = now;
    }
  }
};

Worst reference_check(const Trajectory& tr, const JointVector& start_q) {
  const robot::RobotLimits& l = panda().limits;
  const auto& s = tr.samples;
  const std::size_t n = s.size();
  const double dt = s[1].t - s[0].t;
  Worst w;
  for (std::size_t k = 0; k < n; ++k) {
    w.now = s[k].t;
    w.see(s[k].velocity.norm(), l.translation.velocity, "translational_velocity");
    w.see(s[k].angular_velocity.norm(), l.rotation.velocity, "rotational_velocity");
    w.see(s[k].acceleration.norm(), l.translation.acceleration, "translational_acceleration");
    if (k + 1 < n) {
      w.see((s[k + 1].acceleration - s[k].acceleration).norm() / dt, l.translation.jerk, "translational_jerk");
      w.see((s[k + 1].angular_velocity - s[k].angular_velocity).norm() / dt, l.rotation.acceleration, "rotational_acceleration");
      // Continuity: velocity changes no faster than the acceleration limit allows.
      w.see((s[k + 1].velocity - s[k].velocity).norm() / dt, l.translation.acceleration, "translational_acceleration (step)");
    }
    if (k > 0 && k + 1 < n)
      w.see((s[k + 1].angular_velocity - 2 * s[k].angular_velocity + s[k - 1].angular_velocity).norm() / (dt * dt), l.rotation.jerk,
            "rotational_jerk");
  }
  // From rest and to rest (a Panda holds before and after): the first and last steps.
  w.see(s.front().velocity.norm() / l.control_period, l.translation.acceleration, "step from rest");
  w.see(s.back().velocity.norm() / l.control_period, l.translation.acceleration, "step to rest");
  w.see(s.back().angular_velocity.norm() / l.control_period, l.rotation.acceleration, "rotational step to rest");
  const robot::JointPath path = robot::joint_path(panda(), tr, start_q, 1);
  EXPECT_FALSE(path.unreachable_at) << "the served path is reachable";
  if (path.unreachable_at) return w;
  robot::ArmData d;
  std::vector<JointVector> qd(n), qdd(n), tau(n);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    qd[k] = (path.q[k + 1] - path.q[k - 1]) / (2 * dt);
    qdd[k] = (path.q[k + 1] - 2 * path.q[k] + path.q[k - 1]) / (dt * dt);
  }
  for (std::size_t k = 0; k < n; ++k) {
    w.now = s[k].t;
    for (int i = 0; i < robot::kArmDof; ++i) {
      const double inside = std::min(path.q[k][i] - l.lower[i], l.upper[i] - path.q[k][i]);
      if (inside < 0) w.see(1 + 1e3 * -inside, 1, "joint_position of joint " + std::to_string(i + 1));
    }
    if (k == 0 || k + 1 == n) continue;
    tau[k] = robot::inverse_dynamics(panda().model, d, path.q[k], qd[k], qdd[k]);
    for (int i = 0; i < robot::kArmDof; ++i) {
      const std::string j = " of joint " + std::to_string(i + 1);
      w.see(std::abs(qd[k][i]), l.velocity[i], "joint_velocity" + j);
      w.see(std::abs(qdd[k][i]), l.acceleration[i], "joint_acceleration" + j);
      w.see(std::abs(tau[k][i]), l.torque[i], "joint_torque" + j);
    }
  }
  // Jerk and torque rate from 10 ms differences: a millisecond's differences of a second
  // difference are rounding noise (1e-9 rad / 1e-9 s^3), not the path's.
  const std::size_t h = 10;
  for (std::size_t k = 1 + h; k + 1 + h < n; ++k)
    for (int i = 0; i < robot::kArmDof; ++i) {
      w.now = s[k].t;
      const std::string j = " of joint " + std::to_string(i + 1);
      w.see(std::abs(qdd[k + h][i] - qdd[k - h][i]) / (2 * h * dt), l.jerk[i], "joint_jerk" + j);
      w.see(std::abs(tau[k + h][i] - tau[k - h][i]) / (2 * h * dt), l.torque_rate[i], "joint_torque_rate" + j);
    }
  return w;
}

TEST(PlanProperty, EveryTrajectoryServedIsWithinEveryLimitAt1kHzContinuousAndNeverShorter) {
  std::mt19937 rng(20240607);
  std::uniform_real_distribution<double> u(0, 1);
  int served = 0, scaled = 0, refused = 0, cases = 0;
  double worst = 0;
  std::string worst_what;
  for (int skill_case = 0; skill_case < 12; ++skill_case) {
    LearnParams params;
    params.orientation = std::vector<OrientationMode>{OrientationMode::replay, OrientationMode::dmp,
                                                      OrientationMode::euler}[skill_case % 3];
    const SkillModel model(learn_skill(random_demo(rng), params));
    for (int pair = 0; pair < 4; ++pair, ++cases) {
      RolloutRequest r;
      r.start = Vec3(0.3 + 0.3 * u(rng), -0.35 + 0.25 * u(rng), 0.15 + 0.2 * u(rng));
      r.goal = Vec3(0.3 + 0.3 * u(rng), 0.1 + 0.25 * u(rng), 0.15 + 0.2 * u(rng));
      // Half as asked by the demo, half much faster (down to a quarter of it).
      const double duration = model.skill().tau * (pair % 2 ? 0.25 + 0.75 * u(rng) : 1.0);
      r.duration = duration;
      r.dt = 0.001;
      try {
        const PlannedTrajectory p = plan_trajectory(model, r, panda(), PlanOptions{});
        const Trajectory& t = p.limited.trajectory;
        ++served;
        scaled += p.limited.scale.factor > 1;
        EXPECT_GE(p.limited.scale.factor, 1);
        EXPECT_GE(t.samples.back().t - t.samples.front().t, duration - 1e-9) << "never shorter than asked";
        EXPECT_TRUE(p.limited.feasibility.within_limits());
        // Time-scaled only to within limit_fraction of every limit, the rest kept for tracking (a
        // trajectory scaled to just under a limit was tracked over it, docs/robot.md).
        const double fraction = panda().limits.limit_fraction;
        if (p.limited.scale.factor > 1) {
          const robot::Limit l = p.limited.feasibility.worst();
          EXPECT_LE(p.limited.feasibility.ratio(l), fraction + 1e-9) << robot::limit_name(l) << " factor " << p.limited.scale.factor;
        }
        const Worst w = reference_check(t, p.limited.start_q);
        EXPECT_LE(w.ratio, 1.0) << "skill " << skill_case << " pair " << pair << ": " << w.what << " at " << w.ratio
                                << " of its limit at t = " << w.t << " of " << t.samples.back().t
                                << " s (factor " << p.limited.scale.factor << ")";
        if (w.ratio > worst) {
          worst = w.ratio;
          worst_what = w.what;
        }
        // At any dt: the same request at a coarse random spacing is as continuous.
        RolloutRequest coarse = r;
        coarse.dt = 0.004 + 0.03 * u(rng);
        Trajectory c;
        try {
          c = plan_trajectory(model, coarse, panda(), PlanOptions{}).limited.trajectory;
        } catch (const robot::LimitError& e) {
          ADD_FAILURE() << "served at 1 kHz, refused at dt " << coarse.dt << ": " << e.what();
        }
        for (std::size_t k = 1; k < c.samples.size(); ++k) {
          const double h = c.samples[k].t - c.samples[k - 1].t;
          EXPECT_LE((c.samples[k].angular_velocity - c.samples[k - 1].angular_velocity).norm() / h,
                    panda().limits.rotation.acceleration * 1.02)
              << "angular velocity continuous at dt " << coarse.dt;
          EXPECT_LE((c.samples[k].velocity - c.samples[k - 1].velocity).norm() / h, panda().limits.translation.acceleration * 1.02);
        }
      } catch (const robot::LimitError& e) {
        // What no timing cures: out of reach, or a joint past its range.
        ++refused;
        EXPECT_TRUE(e.kind() == robot::LimitError::Kind::unreachable || e.limit() == robot::Limit::joint_position) << e.what();
      }
    }
  }
  std::printf("%d cases: %d served (%d time-scaled), %d refused; the worst peak %.3f of its limit (%s)\n", cases, served, scaled,
              refused, worst, worst_what.c_str());
  EXPECT_GE(served, cases * 3 / 4);
  EXPECT_GE(scaled, cases / 4);  // the fast half must mostly need slowing: the scaling is exercised
}

TEST(PlanProperty, AServedTurnAboutTheApproachIsReplayedByThePlansMemo) {
  // A demonstration whose hand turns past joint 7's reach (yaw -1.2 to -2.6 rad about pointing
  // down): served turned by pi about the approach (robot/grasp_symmetry.hpp), within every limit;
  // the server's memo (outcome_of, replan) makes the same trajectory again, turn included, from
  // one rollout.
  Demonstration d;
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.1 * i, s = t / 4.0, mj = s * s * s * (10 - 15 * s + 6 * s * s);
    d.t.push_back(t);
    d.position.push_back(Vec3(0.45, 0.0, 0.3) + mj * Vec3(0.05, 0.1, -0.05));
    d.orientation.push_back(gripper_from_hand(quat_from_euler({-1.2 - 1.4 * mj, 0, 0})));
    d.grip.push_back(s > 0.3 && s < 0.7 ? 1 : 0);
  }
  const SkillModel model(learn_skill(d, LearnParams{}));
  RolloutRequest r;
  r.dt = 0.001;
  const PlannedTrajectory p = plan_trajectory(model, r, panda(), PlanOptions{});
  EXPECT_TRUE(p.limited.turned_about_approach);
  EXPECT_TRUE(p.limited.feasibility.within_limits());
  const Worst w = reference_check(p.limited.trajectory, p.limited.start_q);
  EXPECT_LE(w.ratio, 1.0) << w.what << " at t = " << w.t;
  const PlannedTrajectory again = replan(model, r, PlanOptions{}, outcome_of(p));
  EXPECT_TRUE(again.limited.turned_about_approach);
  ASSERT_EQ(again.limited.trajectory.samples.size(), p.limited.trajectory.samples.size());
  for (std::size_t k = 0; k < p.limited.trajectory.samples.size(); ++k) {
    const TrajectorySample &a = p.limited.trajectory.samples[k], &b = again.limited.trajectory.samples[k];
    EXPECT_LT(a.orientation.angularDistance(b.orientation), 1e-12) << k;
    EXPECT_LT((a.position - b.position).norm(), 1e-12) << k;
  }
}

}  // namespace
}  // namespace mimic::plan
