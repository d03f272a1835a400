// The simulator stops like the robot (sim/reflexes.hpp): each reflex by its own signal, a run
// that breaks a limit stopped with the reflex's name and time instead of clipped and run on, one
// within the limits run to its end, none before it starts (an arm placed inside an obstacle is
// refused); and a task that ends holding its object, never one grasped from under its stand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "robot/tool_frame.hpp"
#include "sim/execution.hpp"
#include "sim/reflexes.hpp"

namespace mimic::sim {
namespace {

constexpr double pi = std::numbers::pi;
const robot::Robot& panda() { return robot::Robot::panda(); }

JointVector ready() { return (JointVector() << 0, -pi / 4, 0, -3 * pi / 4, 0, pi / 2, pi / 4).finished(); }

// A minimum-jerk move a -> b in `duration`, TCP pointing down, at 1 kHz.
Trajectory move(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double duration) {
  Trajectory t;
  const Eigen::Quaterniond down = robot::gripper_from_tcp(Eigen::Quaterniond(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX())));
  const int n = static_cast<int>(std::lround(duration * 1000));
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n, s = u * u * u * (10 - 15 * u + 6 * u * u);
    TrajectorySample x;
    x.t = i * 0.001;
    x.position = a + s * (b - a);
    x.velocity = (30 * u * u - 60 * u * u * u + 30 * u * u * u * u) / duration * (b - a);
    x.acceleration = (60 * u - 180 * u * u + 120 * u * u * u) / (duration * duration) * (b - a);
    x.orientation = down;
    t.samples.push_back(x);
  }
  return t;
}

TEST(Reflexes, EachTripsOnItsOwnSignalWithLibfrankasName) {
  const JointVector q = ready(), rest = JointVector::Zero(), tau = JointVector::Constant(1.0);
  const Vector6 still = Vector6::Zero();
  const CartesianTarget calm;
  const auto trip = [&](const JointVector& qq, const JointVector& qd, const Vector6& twist, const CartesianTarget& target,
                        const JointVector& torque) {
    ReflexMonitor m(panda(), tau);
    const auto r = m.check(0.25, qq, qd, twist, target, torque, 0.001);
    return r ? r->name : std::string("none");
  };
  EXPECT_EQ(trip(q, rest, still, calm, tau), "none");
  JointVector beyond = q;
  beyond[6] = 2.9;
  EXPECT_EQ(trip(beyond, rest, still, calm, tau), "joint_position_limits_violation");
  JointVector fast = rest;
  fast[3] = -2.2;
  EXPECT_EQ(trip(q, fast, still, calm, tau), "joint_velocity_violation");
  Vector6 twist = still;
  twist[1] = 1.71;
  EXPECT_EQ(trip(q, rest, twist, calm, tau), "cartesian_velocity_violation");
  twist = still;
  twist[5] = 2.51;
  EXPECT_EQ(trip(q, rest, twist, calm, tau), "cartesian_velocity_violation");
  CartesianTarget jolt;
  jolt.angular_acceleration = Eigen::Vector3d(0, 0, 25.1);
  EXPECT_EQ(trip(q, rest, still, jolt, tau), "cartesian_motion_generator_velocity_discontinuity");
  JointVector heavy = tau;
  heavy[5] = 12.2;
  heavy[5] = 1.0;  // (within the rate from the last command: only the range trips)
  heavy[1] = 87.5;
  ReflexMonitor m(panda(), heavy);
  const auto range = m.check(0, q, rest, still, calm, heavy, 0.001);
  ASSERT_TRUE(range);
  EXPECT_EQ(range->name, "tau_j_range_violation");
  EXPECT_NE(range->detail.find("panda_joint2"), std::string::npos) << range->detail;
  JointVector step = tau;
  step[0] += 1.01;  // 1010 Nm/s
  EXPECT_EQ(trip(q, rest, still, calm, step), "controller_torque_discontinuity");
}

TEST(Reflexes, ARunPastALimitStopsWithTheReflexInsteadOfRunningOn) {
  // 0.6 m in 0.25 s: about 4.5 m/s at its peak, far past the Panda's 1.7 m/s.
  const Trajectory fast = move({0.45, -0.3, 0.3}, {0.45, 0.3, 0.3}, 0.25);
  ExecutionOptions o;
  o.hold = 0.3;
  const ExecutionReport r = execute(fast, std::nullopt, o);
  ASSERT_TRUE(r.reflex);
  EXPECT_GE(r.reflex->t, 0);
  EXPECT_LT(r.reflex->t, 0.25);
  EXPECT_FALSE(r.reflex->detail.empty());
  EXPECT_LT(r.simulated_time, 0.5 + 0.25);  // stopped there, not run to the end of the hold
  // The same run with the reflexes off (the robot's limits not enforced) runs on to the end.
  o.reflexes = false;
  const ExecutionReport on = execute(fast, std::nullopt, o);
  EXPECT_FALSE(on.reflex);
  EXPECT_NEAR(on.simulated_time, 0.5 + 0.25 + 0.3, 0.01);
}

TEST(Reflexes, ARunWithinTheLimitsTripsNone) {
  const Trajectory calm = move({0.45, -0.3, 0.3}, {0.45, 0.3, 0.3}, 2.5);
  ExecutionOptions o;
  o.hold = 0.5;
  const ExecutionReport r = execute(calm, std::nullopt, o);
  EXPECT_FALSE(r.reflex) << r.reflex->name << " " << r.reflex->detail;
  EXPECT_LT(r.position_rms, 5e-3);
}

TEST(Scene, ATrajectoryThatEndsHoldingSucceedsWithTheSpongeHeldAtTheGoal) {
  // Down onto the sponge, close, lift and carry it away: the gripper never opens.
  Trajectory t = move({0.45, -0.25, 0.20}, {0.45, -0.25, 0.12}, 1.5);
  for (auto& s : t.samples) s.gripper = 0;
  Trajectory rest = move({0.45, -0.25, 0.12}, {0.45, 0.20, 0.30}, 3.0);
  const double after = t.samples.back().t + 1.0;
  for (TrajectorySample s : rest.samples) {
    s.t += after;
    s.gripper = 1;
    t.samples.push_back(s);
  }
  // (A second at the sponge with the gripper closing.)
  std::vector<TrajectorySample> dwell;
  for (int i = 1; i < 1000; ++i) {
    TrajectorySample s = t.samples[1500];
    s.velocity.setZero();
    s.acceleration.setZero();
    s.t = 1.5 + i * 0.001;
    s.gripper = i > 200 ? 1 : 0;
    dwell.push_back(s);
  }
  t.samples.insert(t.samples.begin() + 1501, dwell.begin(), dwell.end());
  const Scene scene = paper_scene(t);
  EXPECT_TRUE(scene.held);
  EXPECT_TRUE(scene.goal.contains(t.samples.back().position));
  EXPECT_FALSE(scene.goal.contains(Eigen::Vector3d(0.45, 0.20, 0.02)));  // dropped on the table: no
  ExecutionOptions o;
  o.hold = 1.0;
  const ExecutionReport r = execute(t, scene, o);
  EXPECT_FALSE(r.reflex) << r.reflex->name << " " << r.reflex->detail;
  EXPECT_TRUE(r.has_task && r.held_task);
  EXPECT_TRUE(r.success) << r.payload_final.transpose();
}

TEST(Reflexes, NoneBeforeTheStartAnArmPlacedInsideAnObstacleIsRefusedNamingIt) {
  // A block where the hand starts: the contact would fling the arm past its joint speeds at the
  // first tick. Refused before the run, naming the object; the same block clear of the arm runs.
  const Trajectory calm = move({0.45, -0.3, 0.3}, {0.45, 0.0, 0.3}, 1.5);
  Scene scene;
  SceneObject block;
  block.name = "block";
  block.pose.translation() = Eigen::Vector3d(0.45, -0.3, 0.36);
  block.half_extents = Eigen::Vector3d(0.05, 0.05, 0.05);
  scene.objects.push_back(block);
  ExecutionOptions o;
  o.hold = 0.2;
  try {
    execute(calm, scene, o);
    FAIL() << "ran with the hand inside the block";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scene");
    EXPECT_NE(std::string(e.what()).find("inside the block"), std::string::npos) << e.what();
  }
  scene.objects.front().pose.translation() = Eigen::Vector3d(0.45, 0.4, 0.05);
  const ExecutionReport r = execute(calm, scene, o);
  EXPECT_FALSE(r.reflex) << r.reflex->name << " " << r.reflex->detail;
  EXPECT_GT(r.min_obstacle_distance, 0);
}

TEST(Reflexes, AReflexWhereTheArmMeetsAnObstacleNamesIt) {
  // A post in the hand's way: the run stops where the contact trips a reflex, and says which
  // object the arm touches.
  const Trajectory calm = move({0.45, -0.3, 0.3}, {0.45, 0.3, 0.3}, 1.5);
  Scene scene;
  SceneObject post;
  post.name = "post";
  post.pose.translation() = Eigen::Vector3d(0.45, 0.0, 0.3);
  post.half_extents = Eigen::Vector3d(0.03, 0.03, 0.3);
  scene.objects.push_back(post);
  ExecutionOptions o;
  o.hold = 0.2;
  const ExecutionReport r = execute(calm, scene, o);
  ASSERT_TRUE(r.reflex);
  EXPECT_NE(r.reflex->detail.find("the arm touching the post"), std::string::npos) << r.reflex->name << " " << r.reflex->detail;
  EXPECT_GT(r.reflex->t, 0.3);
}

TEST(Scene, AGraspFromBelowIsRefusedByThePaperScene) {
  // The TCP's approach pointing up where the gripper closes: its hand is under the sponge, where
  // the sponge's stand is. The scene says so instead of a run that meets the stand.
  Trajectory t = move({0.45, -0.25, 0.20}, {0.45, 0.20, 0.30}, 2.0);
  const Eigen::Quaterniond up = robot::gripper_from_tcp(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())));
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    t.samples[i].orientation = up;
    t.samples[i].gripper = i > 500 ? 1 : 0;
  }
  try {
    paper_scene(t);
    FAIL() << "a scene for a grasp from below";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trajectory");
    EXPECT_NE(std::string(e.what()).find("from below"), std::string::npos) << e.what();
  }
  // Pointing down, the same trajectory gets its scene.
  const Eigen::Quaterniond down = robot::gripper_from_tcp(Eigen::Quaterniond(Eigen::AngleAxisd(pi - 0.3, Eigen::Vector3d::UnitX())));
  for (auto& s : t.samples) s.orientation = down;
  EXPECT_NO_THROW(paper_scene(t));
}

}  // namespace
}  // namespace mimic::sim
