// The robot library: the Panda's limits in one place, another robot from its files, the joint
// path of a Cartesian path, the limit check's scaling laws, and time scaling or refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/error.hpp"
#include "robot/grasp_symmetry.hpp"
#include "robot/limited_trajectory.hpp"
#include "robot/path_ik.hpp"
#include "robot/robot.hpp"
#include "robot/tool_frame.hpp"

namespace mimic::robot {
namespace {

constexpr double pi = std::numbers::pi;
const Robot& panda() { return Robot::panda(); }

// The gripper-frame orientation of a TCP pointing down, turned `yaw` about the vertical.
Quat pointing_down(double yaw = 0) {
  return gripper_from_tcp(Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(pi, Vec3::UnitX())));
}

// A minimum-jerk move a -> b of `duration` turning `yaw` about the vertical, sampled every dt,
// `factor` times slower (the same path).
Trajectory move(const Vec3& a, const Vec3& b, double yaw, double duration, double dt, double factor = 1) {
  Trajectory t;
  const double T = duration * factor;
  const int n = static_cast<int>(std::lround(T / dt));
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    const double s = u * u * u * (10 - 15 * u + 6 * u * u);
    const double ds = (30 * u * u - 60 * u * u * u + 30 * u * u * u * u) / T;
    const double dds = (60 * u - 180 * u * u + 120 * u * u * u) / (T * T);
    TrajectorySample x;
    x.t = i * dt;
    x.position = a + s * (b - a);
    x.velocity = ds * (b - a);
    x.acceleration = dds * (b - a);
    x.orientation = pointing_down(s * yaw);
    x.angular_velocity = Vec3(0, 0, ds * yaw);
    t.samples.push_back(x);
  }
  return t;
}

TEST(RobotLimits, ThePandasNumbersInOnePlace) {
  const RobotLimits& l = panda().limits;
  EXPECT_EQ(panda().name, "panda");
  const JointVector velocity = (JointVector() << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();
  const JointVector acceleration = (JointVector() << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
  const JointVector jerk = (JointVector() << 7500, 3750, 5000, 6250, 7500, 10000, 10000).finished();
  const JointVector torque = (JointVector() << 87, 87, 87, 87, 12, 12, 12).finished();
  EXPECT_EQ(l.velocity, velocity);
  EXPECT_EQ(l.acceleration, acceleration);
  EXPECT_EQ(l.jerk, jerk);
  EXPECT_EQ(l.torque, torque);
  EXPECT_EQ(l.torque_rate, JointVector::Constant(1000));
  EXPECT_EQ(l.lower[3], -3.0718);
  EXPECT_EQ(l.upper[5], 3.7525);
  EXPECT_EQ(l.translation.velocity, 1.7);
  EXPECT_EQ(l.translation.acceleration, 13.0);
  EXPECT_EQ(l.translation.jerk, 6500.0);
  EXPECT_EQ(l.rotation.velocity, 2.5);
  EXPECT_EQ(l.rotation.acceleration, 25.0);
  EXPECT_EQ(l.rotation.jerk, 12500.0);
  EXPECT_EQ(l.joint_names[0], "panda_joint1");
  EXPECT_EQ(l.control_period, 0.001);
}

TEST(RobotLimits, AnotherRobotIsAnotherFile) {
  // The same arm with half the Cartesian speed: a data file, no code.
  nlohmann::json j = nlohmann::json::parse(panda_limits_json());
  j["robot"] = "slow_panda";
  j["cartesian"]["translation"]["velocity"] = 0.85;
  const Robot slow = Robot::load(panda_urdf(), j.dump());
  EXPECT_EQ(slow.name, "slow_panda");
  EXPECT_EQ(slow.limits.translation.velocity, 0.85);
  EXPECT_EQ(slow.limits.velocity, panda().limits.velocity);
  // What the file gets wrong is named.
  j["joints"]["names"][3] = "elbow";
  try {
    Robot::load(panda_urdf(), j.dump());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "joints.names[3]");
    EXPECT_NE(std::string(e.what()).find("panda_joint4"), std::string::npos);
  }
  j = nlohmann::json::parse(panda_limits_json());
  j["cartesian"]["rotation"]["jerk"] = -1;
  try {
    Robot::load(panda_urdf(), j.dump());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "cartesian.rotation.jerk");
  }
}

TEST(PathIk, FollowsThePathOnOneBranchHoldingTheStartPosture) {
  const Trajectory t = move({0.45, -0.25, 0.25}, {0.5, 0.2, 0.35}, 0.8, 2.0, 0.001);
  Eigen::Isometry3d first = Eigen::Isometry3d::Identity();
  first.translation() = t.samples.front().position;
  first.linear() = tcp_from_gripper(t.samples.front().orientation).toRotationMatrix();
  const auto start = start_configuration(panda(), first);
  ASSERT_TRUE(start);
  EXPECT_GT(start->limit_margin, 0.3);
  const JointPath path = joint_path(panda(), t, start->q);
  ASSERT_FALSE(path.unreachable_at);
  ASSERT_EQ(path.q.size(), t.samples.size());
  ArmData d;
  double largest_step = 0;
  for (std::size_t k = 0; k < path.q.size(); ++k) {
    const Eigen::Isometry3d& x = forward_kinematics(panda().model, d, path.q[k]);
    EXPECT_LT((x.translation() - t.samples[k].position).norm(), 2e-6) << k;
    const Quat q_tool(x.linear());
    EXPECT_LT(q_tool.angularDistance(tcp_from_gripper(t.samples[k].orientation)), 2e-5) << k;
    if (k) largest_step = std::max(largest_step, (path.q[k] - path.q[k - 1]).cwiseAbs().maxCoeff());
  }
  // No branch flip: at 1 kHz no joint moves more than its top speed allows in a millisecond.
  EXPECT_LT(largest_step, 2.61e-3);
  // Every 10th sample solved gives the same path there (to the discretization of the nullspace's
  // first-order pull toward the start posture).
  const JointPath coarse = joint_path(panda(), t, start->q, 10);
  ASSERT_EQ(coarse.q.size(), (t.samples.size() - 1) / 10 + 1);
  for (std::size_t k = 0; k < coarse.q.size(); ++k) EXPECT_LT((coarse.q[k] - path.q[10 * k]).norm(), 1e-3) << k;
}

TEST(PathIk, NamesTheFirstTimeOutOfReach) {
  // Straight out along x to 1.2 m: the arm's reach ends on the way.
  const Trajectory t = move({0.5, 0, 0.3}, {1.2, 0, 0.3}, 0, 2.0, 0.01);
  const auto start = start_configuration(panda(), [&] {
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.translation() = t.samples.front().position;
    x.linear() = tcp_from_gripper(t.samples.front().orientation).toRotationMatrix();
    return x;
  }());
  ASSERT_TRUE(start);
  const JointPath path = joint_path(panda(), t, start->q);
  ASSERT_TRUE(path.unreachable_at);
  EXPECT_GT(*path.unreachable_at, 0.3);
  EXPECT_LT(*path.unreachable_at, 2.0);
  EXPECT_EQ(path.q.size(), static_cast<std::size_t>(std::lround(*path.unreachable_at / 0.01)));
}

TEST(LimitCheck, PeaksScaleWithThePowersOfTheFactor) {
  // The peaks of a move at factor 2, from its profile at factor 1, equal those measured on the
  // same path (the same poses and joint path) run twice as slow: velocities / 2, accelerations
  // / 4, jerks / 8, torques G + (M qdd + C qd) / 4.
  const Trajectory fast = move({0.4, -0.3, 0.3}, {0.5, 0.25, 0.25}, 1.2, 1.0, 0.002);
  const Trajectory slow = move({0.4, -0.3, 0.3}, {0.5, 0.25, 0.25}, 1.2, 1.0, 0.004, 2.0);
  ASSERT_EQ(fast.samples.size(), slow.samples.size());
  const Assessment a = assess_trajectory(panda(), fast);
  ASSERT_FALSE(a.unreachable_at);
  const JointPath path_fast = joint_path(panda(), fast, a.start_q);
  JointPath path_slow = path_fast;
  for (double& t : path_slow.t) t *= 2;
  const Feasibility predicted = RateProfile(panda(), fast, &path_fast).at(2.0);
  const Feasibility measured = RateProfile(panda(), slow, &path_slow).at(1.0);
  ASSERT_TRUE(predicted.joints_checked && measured.joints_checked);
  for (int i = 0; i < kLimitCount; ++i) {
    const auto l = static_cast<Limit>(i);
    EXPECT_NEAR(predicted[l].peak, measured[l].peak, 1e-6 * std::max(1.0, std::abs(measured[l].peak))) << limit_name(l);
    EXPECT_NEAR(predicted[l].t, measured[l].t, 1e-9) << limit_name(l);
  }
  EXPECT_NEAR(predicted[Limit::translational_velocity].peak, a.feasibility[Limit::translational_velocity].peak / 2, 1e-9);
  EXPECT_NEAR(predicted[Limit::translational_acceleration].peak, a.feasibility[Limit::translational_acceleration].peak / 4, 1e-9);
}

TEST(LimitedTrajectory, TooFastIsMadeSlowerByTheLeastFactorThatFits) {
  // 0.6 m and 1.5 rad in 0.3 s: about 3.8 m/s and 9 rad/s at the peak.
  const auto make = [](double factor, Trajectory& out) { out = move({0.4, -0.3, 0.3}, {0.5, 0.25, 0.25}, 1.5, 0.3, 0.001, factor); };
  const LimitedTrajectory l = limit_trajectory(panda(), make);
  EXPECT_GT(l.scale.factor, 2);
  ASSERT_TRUE(l.scale.binding);
  EXPECT_TRUE(l.feasibility.within_limits());
  // Slower by the factor, and the eased ends' seconds.
  EXPECT_GT(l.eased.start, 0);
  EXPECT_GT(l.eased.end, 0);
  EXPECT_NEAR(l.trajectory.samples.back().t, 0.3 * l.scale.factor + l.eased.start + l.eased.end, 2e-3);
  // It binds: the binding limit is near its fraction of the limit, not far below it.
  const double ratio = l.feasibility.ratio(*l.scale.binding);
  EXPECT_GT(ratio, 0.9 * panda().limits.limit_fraction) << limit_name(*l.scale.binding);
  EXPECT_LE(ratio, 1.0);
  // A slower move within every limit is served as asked.
  const auto gentle = [](double factor, Trajectory& out) { out = move({0.4, -0.3, 0.3}, {0.5, 0.25, 0.25}, 0.5, 3.0, 0.01, factor); };
  const LimitedTrajectory g = limit_trajectory(panda(), gentle);
  EXPECT_EQ(g.scale.factor, 1);
  EXPECT_FALSE(g.scale.binding);
  EXPECT_TRUE(g.feasibility.within_limits());
}

TEST(LimitedTrajectory, TimeScalingOffRefusesNamingTheLimitAndItsPeak) {
  const auto make = [](double factor, Trajectory& out) { out = move({0.4, -0.3, 0.3}, {0.5, 0.25, 0.25}, 0, 0.3, 0.001, factor); };
  LimitOptions o;
  o.time_scaling = false;
  try {
    limit_trajectory(panda(), make, o);
    FAIL();
  } catch (const LimitError& e) {
    EXPECT_EQ(e.kind(), LimitError::Kind::limit);
    EXPECT_EQ(e.field(), "duration");
    ASSERT_TRUE(e.limit());
    const std::string what = e.what();
    EXPECT_NE(what.find(limit_name(*e.limit())), std::string::npos) << what;
    EXPECT_NE(what.find("peaks at"), std::string::npos) << what;
    EXPECT_NE(what.find("time_scaling=off"), std::string::npos) << what;
  }
}

TEST(LimitedTrajectory, AJointPastItsRangeIsRefusedWhateverTheTiming) {
  // Turning the hand 2.5 turns about the vertical: joint 7 runs out of range.
  const auto make = [](double factor, Trajectory& out) { out = move({0.5, 0, 0.3}, {0.5, 0.05, 0.3}, 5 * pi, 20.0, 0.01, factor); };
  try {
    limit_trajectory(panda(), make);
    FAIL();
  } catch (const LimitError& e) {
    EXPECT_EQ(e.kind(), LimitError::Kind::limit) << e.what();
    ASSERT_TRUE(e.limit());
    EXPECT_EQ(*e.limit(), Limit::joint_position);
    EXPECT_NE(std::string(e.what()).find("panda_joint"), std::string::npos) << e.what();
  }
}

TEST(GraspSymmetry, TurnsTheToolByPiAboutItsApproachAndNothingElse) {
  const Trajectory made = move({0.4, -0.3, 0.3}, {0.5, 0.25, 0.25}, 1.2, 1.0, 0.01);
  Trajectory turned = made;
  turn_about_approach(turned);
  for (std::size_t k = 0; k < made.samples.size(); ++k) {
    const TrajectorySample &a = made.samples[k], &b = turned.samples[k];
    const Eigen::Matrix3d ra = tcp_from_gripper(a.orientation).toRotationMatrix(), rb = tcp_from_gripper(b.orientation).toRotationMatrix();
    EXPECT_LT((rb.col(2) - ra.col(2)).norm(), 1e-12) << k;  // the same approach
    EXPECT_LT((rb.col(0) + ra.col(0)).norm(), 1e-12) << k;  // the fingers' axis reversed
    EXPECT_LT((rb.col(1) + ra.col(1)).norm(), 1e-12) << k;
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.angular_velocity, b.angular_velocity);
    EXPECT_EQ(a.gripper, b.gripper);
  }
  // Twice is the identity (the same rotation).
  turn_about_approach(turned);
  for (std::size_t k = 0; k < made.samples.size(); ++k)
    EXPECT_LT(turned.samples[k].orientation.angularDistance(made.samples[k].orientation), 1e-12) << k;
}

TEST(LimitedTrajectory, AWristPastJoint7sRangeIsServedTurnedByPiAboutTheApproach) {
  // The tool pointing down and turning from yaw -1.2 to -2.6 about the vertical: joint 7 would
  // pass its range (it turns against the yaw from the ready pose's 0.785 rad), whichever start
  // the path tries; the same grasp turned by pi (yaw 1.9 to 0.5) fits.
  const auto made = [](double factor, Trajectory& out) {
    out = move({0.45, 0.0, 0.3}, {0.5, 0.1, 0.25}, -1.4, 2.0, 0.01, factor);
    for (TrajectorySample& s : out.samples) s.orientation = gripper_from_tcp(Quat(Eigen::AngleAxisd(-1.2, Vec3::UnitZ())) * tcp_from_gripper(s.orientation));
  };
  LimitOptions direct;
  direct.gripper_symmetry = false;
  try {
    limit_trajectory(panda(), made, direct);
    FAIL() << "the demonstrated orientation fits: the test no longer tests the symmetry";
  } catch (const LimitError& e) {
    ASSERT_TRUE(e.limit()) << e.what();
    EXPECT_EQ(*e.limit(), Limit::joint_position);
    EXPECT_NE(std::string(e.what()).find("panda_joint7"), std::string::npos) << e.what();
  }
  const LimitedTrajectory l = limit_trajectory(panda(), made);
  EXPECT_TRUE(l.turned_about_approach);
  EXPECT_TRUE(l.feasibility.within_limits());
  EXPECT_GE(l.feasibility[Limit::joint_position].margin, panda().limits.joint_position_margin);
  // What is served is what the robot does: every sample turned (one choice, no flip mid-way),
  // and the arm's start puts the tool on the served first pose.
  Trajectory expected;
  made(l.scale.factor, expected);
  ease_ends(expected, {});
  ASSERT_EQ(expected.samples.size(), l.trajectory.samples.size());
  for (std::size_t k = 0; k < expected.samples.size(); ++k) {
    EXPECT_LT(l.trajectory.samples[k].orientation.angularDistance(turned_about_approach(expected.samples[k].orientation)), 1e-9) << k;
    EXPECT_LT((l.trajectory.samples[k].position - expected.samples[k].position).norm(), 1e-12) << k;
  }
  ArmData d;
  const Eigen::Isometry3d& x = forward_kinematics(panda().model, d, l.start_q);
  EXPECT_LT(Quat(x.linear()).angularDistance(tcp_from_gripper(l.trajectory.samples.front().orientation)), 1e-4);
  EXPECT_LT((x.translation() - l.trajectory.samples.front().position).norm(), 1e-5);
  // The served trajectory as it is keeps the margin (a checker finds the same path).
  const Assessment a = assess_trajectory(panda(), l.trajectory);
  EXPECT_FALSE(a.unreachable_at);
  EXPECT_TRUE(a.feasibility.within(Limit::joint_position));
}

TEST(LimitedTrajectory, AnOrientationWithinTheRangesIsServedAsMade) {
  const auto gentle = [](double factor, Trajectory& out) { out = move({0.4, -0.3, 0.3}, {0.5, 0.25, 0.25}, 0.5, 3.0, 0.01, factor); };
  const LimitedTrajectory g = limit_trajectory(panda(), gentle);
  EXPECT_FALSE(g.turned_about_approach);
  Trajectory made;
  gentle(1, made);
  ease_ends(made, {});
  for (std::size_t k = 0; k < made.samples.size(); ++k)
    EXPECT_LT(g.trajectory.samples[k].orientation.angularDistance(made.samples[k].orientation), 1e-12) << k;
}

TEST(LimitedTrajectory, OutOfReachNamesTheFirstUnreachableTime) {
  const auto make = [](double factor, Trajectory& out) { out = move({0.5, 0, 0.3}, {1.2, 0, 0.3}, 0, 4.0, 0.01, factor); };
  try {
    limit_trajectory(panda(), make);
    FAIL();
  } catch (const LimitError& e) {
    EXPECT_EQ(e.kind(), LimitError::Kind::unreachable);
    EXPECT_EQ(e.field(), "goal");
    EXPECT_GT(e.t(), 0.5);
    EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos);
  }
}

}  // namespace
}  // namespace mimic::robot
