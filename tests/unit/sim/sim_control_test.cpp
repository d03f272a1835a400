// The simulator's controller, gripper, inverse kinematics, trajectory targets and scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/error.hpp"
#include "sim/execution.hpp"
#include "robot/inverse_kinematics.hpp"
#include "sim/trajectory_target.hpp"

namespace mimic::sim {
using namespace mimic::robot;
namespace {

constexpr double pi = std::numbers::pi;

JointVector ready() { return (JointVector() << 0, -pi / 4, 0, -3 * pi / 4, 0, pi / 2, pi / 4).finished(); }

// The gripper-frame orientation (what a trajectory carries) of a TCP pointing down, x along +x.
Eigen::Quaterniond gripper_pointing_down() {
  return gripper_from_tcp(Eigen::Quaterniond(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX())));
}

// A minimum-jerk line, sampled at 100 Hz, TCP pointing down.
Trajectory min_jerk_move(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double duration) {
  Trajectory t;
  for (int i = 0; i <= static_cast<int>(duration * 100); ++i) {
    const double u = i / (duration * 100), s = u * u * u * (10 - 15 * u + 6 * u * u);
    const double ds = (30 * u * u - 60 * u * u * u + 30 * u * u * u * u) / duration;
    const double dds = (60 * u - 180 * u * u + 120 * u * u * u) / (duration * duration);
    TrajectorySample x;
    x.t = i * 0.01;
    x.position = a + s * (b - a);
    x.velocity = ds * (b - a);
    x.acceleration = dds * (b - a);
    x.orientation = gripper_pointing_down();
    t.samples.push_back(x);
  }
  return t;
}

TEST(TrajectoryTarget, TcpOfAFlatHandPointsDown) {
  // The paper's gripper frame of a flat hand, fingers along +x: the ready pose's diag(1, -1, -1).
  const Eigen::Quaterniond gripper(Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitY()));
  const Eigen::Matrix3d r = tcp_from_gripper(gripper).toRotationMatrix();
  EXPECT_LT((r - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm(), 1e-12);
  EXPECT_LT(gripper_from_tcp(tcp_from_gripper(gripper)).angularDistance(gripper), 1e-12);
}

TEST(TrajectoryTarget, InterpolatesBetweenSamplesAndHoldsTheEnds) {
  const Trajectory t = min_jerk_move({0.5, -0.2, 0.3}, {0.5, 0.2, 0.3}, 1.0);
  for (std::size_t i = 0; i < t.samples.size(); i += 7) {
    const TrajectoryPoint p = trajectory_point(t, t.samples[i].t);
    EXPECT_LT((p.target.position - t.samples[i].position).norm(), 1e-12);
    EXPECT_LT((p.target.velocity - t.samples[i].velocity).norm(), 1e-12);
  }
  // Between samples the cubic Hermite follows the quintic to well under a micrometre.
  const double tm = 0.505, u = tm, s = u * u * u * (10 - 15 * u + 6 * u * u);
  EXPECT_LT((trajectory_point(t, tm).target.position - Eigen::Vector3d(0.5, -0.2 + 0.4 * s, 0.3)).norm(), 1e-7);
  const TrajectoryPoint after = trajectory_point(t, 5.0);
  EXPECT_LT((after.target.position - t.samples.back().position).norm(), 1e-12);
  EXPECT_EQ(after.target.velocity.norm(), 0.0);
}

TEST(InverseKinematics, ReachesThePapersStartsPointingDownAt40DegreesYaw) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.37, -0.34, 0.22), Eigen::Vector3d(0.50, -0.25, 0.21),
                                  Eigen::Vector3d(0.55, -0.34, 0.28)}) {
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = p;
    target.linear() = (Eigen::AngleAxisd(40 * pi / 180, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX())).toRotationMatrix();
    const auto ik = solve_ik_best(m, target);
    ASSERT_TRUE(ik.has_value());
    const Eigen::Isometry3d x = forward_kinematics(m, d, ik->q);
    EXPECT_LT((x.translation() - p).norm(), 1e-4);
    EXPECT_LT(Eigen::AngleAxisd(x.linear() * target.linear().transpose()).angle(), 1e-3);
    EXPECT_GT(ik->limit_margin, 0.2);  // the fact sheet found margins of 0.72-1.33 rad
  }
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0, 0.3);
  EXPECT_FALSE(solve_ik_best(m, far).has_value());
}

// Gravity compensation alone (no stiffness) with the model matching the plant: the pose holds.
TEST(Control, GravityCompensationHoldsAPoseWithin1mmOver2s) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  PandaSim sim(panda_description());
  const JointVector q0 = (JointVector() << -0.34, 0.18, -0.13, -2.16, 0.03, 2.34, -0.4).finished();
  sim.set_arm_state(q0, JointVector::Zero());
  sim.set_finger_position(0.04);
  sim.set_gripper_target(0.04, 20);
  const Eigen::Vector3d start = forward_kinematics(m, d, q0).translation();
  double drift = 0;
  for (int k = 0; k < 2000; ++k) {
    sim.apply_arm_torque(gravity_torques(m, d, sim.q()));
    sim.step();
    drift = std::max(drift, (forward_kinematics(m, d, sim.q()).translation() - start).norm());
  }
  std::printf("TCP drift under gravity compensation over 2 s: %.3g mm\n", drift * 1e3);
  EXPECT_LT(drift, 1e-3);
  // Without it the arm falls: the test can tell.
  PandaSim falling(panda_description());
  falling.set_arm_state(q0, JointVector::Zero());
  for (int k = 0; k < 200; ++k) falling.step();
  EXPECT_GT((forward_kinematics(m, d, falling.q()).translation() - start).norm(), 1e-2);
}

TEST(Control, ImpedanceHoldsAPoseWithin1mmOver2s) {
  Trajectory hold;
  TrajectorySample s;
  s.position = Eigen::Vector3d(0.45, 0.0, 0.30);
  s.orientation = gripper_pointing_down();
  hold.samples.push_back(s);
  s.t = 2.0;
  hold.samples.push_back(s);
  ExecutionOptions o;
  o.settle = 0;
  o.hold = 0;
  const ExecutionReport r = execute(hold, std::nullopt, o);
  EXPECT_LT(r.position_max, 1e-3);
  EXPECT_LT(r.orientation_max, 1e-3);
}

// docs/simulator.md ("Controller"): the same 0.449 m move in 2 s at K = 200 / 10 lags 74 mm under the
// paper's law (damping on the absolute velocity) and 17 mm with feed-forward tracking.
TEST(Control, TrackingLawFollowsAFastMoveFarBetterThanThePapersLaw) {
  const Trajectory move = min_jerk_move({0.50, -0.25, 0.31}, {0.50, 0.19, 0.40}, 2.0);
  ExecutionOptions o;
  o.control.translational_stiffness = 200;
  o.control.rotational_stiffness = 10;
  o.control.nullspace_stiffness = 0.5;
  o.hold = 1.5;
  const ExecutionReport tracking = execute(move, std::nullopt, o);
  o.control.law = ImpedanceLaw::paper;
  const ExecutionReport paper = execute(move, std::nullopt, o);
  std::printf("max error: tracking %.1f mm, paper %.1f mm (fact sheet 17.1 / 74.0)\n", tracking.position_max * 1e3,
              paper.position_max * 1e3);
  EXPECT_LT(tracking.position_max, 0.025);
  EXPECT_GT(paper.position_max, 0.050);
  EXPECT_LT(tracking.final_position_error, 0.003);
}

TEST(Control, LimitTorqueClipsToTheTorqueAndTorqueRateLimits) {
  // libfranka's limit_rate, on request: by default a command past a limit trips a reflex instead
  // (sim/reflexes.hpp), as on a Panda.
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  ImpedanceOptions o;
  EXPECT_FALSE(o.limit_torque);
  o.limit_torque = true;
  o.translational_stiffness = 3000;
  ImpedanceController c(m, o);
  const JointVector q = ready();
  c.reset(q, gravity_torques(m, d, q));
  CartesianTarget far;  // 30 cm away: the raw command would be hundreds of Nm
  far.position = forward_kinematics(m, d, q).translation() + Eigen::Vector3d(0.3, 0.3, -0.2);
  far.orientation = Eigen::Quaterniond(forward_kinematics(m, d, q).linear());
  JointVector last = gravity_torques(m, d, q);
  bool saturated = false;
  for (int k = 0; k < 300; ++k) {
    const JointVector tau = c.update(q, JointVector::Zero(), far);
    EXPECT_LE((tau - last).cwiseAbs().maxCoeff(), 1.0 + 1e-9);
    EXPECT_LE((tau.cwiseAbs() - m.max_effort).maxCoeff(), 1e-9);
    saturated |= c.status().saturated;
    last = tau;
  }
  EXPECT_TRUE(saturated);
}

TEST(Control, PapersLawIsExactlyJTransposeForcePlusCoriolisAndGravity) {
  // Hand-computed with the model's own terms: tau = J^T (-K e - D J qd) + C qd + G, no posture
  // term (the tracking law adds one: they differ by exactly it when the trajectory terms vanish).
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  ImpedanceOptions o;
  o.law = ImpedanceLaw::paper;
  o.limit_torque = false;  // the robot's limits, checked separately
  o.cutoff_frequency = 1000;  // (libfranka's command filter off: the law itself)
  ImpedanceController paper(m, o);
  const JointVector q = ready() + (JointVector() << 0.1, -0.05, 0.08, 0.1, -0.1, 0.05, 0.2).finished();
  const JointVector qd = (JointVector() << 0.2, -0.1, 0.15, 0.05, -0.2, 0.1, 0.3).finished();
  paper.reset(ready(), JointVector::Zero());  // a posture other than q: a posture term would show
  const Eigen::Isometry3d x = forward_kinematics(m, d, q);
  CartesianTarget target;
  target.position = x.translation() + Eigen::Vector3d(0.01, -0.02, 0.015);
  target.orientation = Eigen::Quaterniond(x.linear());  // no orientation error: e_o = 0
  target.velocity = Eigen::Vector3d(0.3, 0.1, 0);       // ignored by the paper's law
  const JointVector tau = paper.update(q, qd, target);
  const Jacobian j = tool_jacobian(m, d);
  Vector6 e = Vector6::Zero(), k, damp;
  e.head<3>() = x.translation() - target.position;
  k << 600, 600, 600, 40, 40, 40;
  damp = 2 * k.cwiseSqrt();
  const JointVector expected = j.transpose() * (-k.cwiseProduct(e) - damp.cwiseProduct(j * qd)) +
                               coriolis_torques(m, d, q, qd) + gravity_torques(m, d, q);
  EXPECT_NEAR((tau - expected).cwiseAbs().maxCoeff(), 0, 1e-9);
}

// Joint limits hold against a torque pushing a joint into them (they enter the solver only
// near a limit, so this also checks that they arm in time).
TEST(Plant, JointLimitsStopAJointDrivenIntoThem) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  PandaSim sim(panda_description());
  JointVector q = ready();
  q[6] = 2.5;  // joint 7, limit 2.8973
  q[3] = -0.4;  // joint 4, limit -0.0698
  sim.set_arm_state(q, JointVector::Zero());
  double worst = -1;
  for (int k = 0; k < 1500; ++k) {
    JointVector tau = gravity_torques(m, d, sim.q());
    tau[6] += 5.0;   // toward the upper limit
    tau[3] += 30.0;  // toward the upper limit
    sim.apply_arm_torque(tau);
    sim.step();
    worst = std::max({worst, sim.q()[6] - m.upper[6], sim.q()[3] - m.upper[3]});
  }
  EXPECT_LT(worst, 0.02);  // the impact overshoots by a few mrad (Bullet's limits are soft, ERP 0.2)
  EXPECT_NEAR(sim.q()[6], m.upper[6], 0.01);  // it got there and stopped
  EXPECT_NEAR(sim.q()[3], m.upper[3], 0.01);
}

// The fingers close on whatever is between them, symmetric about the hand (the gear), and
// squeeze with at most the force limit: friction (mu = 1 on both pads) then holds up to twice
// that force, so a 0.6 kg block (5.9 N) slips out of a 2 N grip and stays in a 20 N one.
TEST(Gripper, ClosesSymmetricallyOnAnObjectAndHoldsWithItsForceLimit) {
  const ArmModel& m = ArmModel::panda();
  ArmData d;
  const Eigen::Isometry3d tcp = forward_kinematics(m, d, ready());
  const auto hold = [&](double force, double mass, double* width) {
    PandaSim sim(panda_description());
    sim.set_arm_state(ready(), JointVector::Zero());
    SceneObject block;
    block.name = "block";
    block.pose = tcp;  // between the pads
    block.half_extents = Eigen::Vector3d(0.01, 0.025, 0.01);  // 5 cm across the fingers
    block.mass = mass;
    block.friction = 1.0;
    block.obstacle = false;
    const int id = sim.add_object(block);
    sim.set_finger_position(mass > 0 ? 0.025 : 0.04);  // touching a free block, open for a fixed one
    sim.set_gripper_target(0.0, force);
    for (int k = 0; k < 1000; ++k) {
      sim.apply_arm_torque(gravity_torques(m, d, sim.q()));
      sim.step();
    }
    if (width) *width = 2 * sim.finger_position();
    // How far it slipped between the pads (the arm itself sags: the payload is not in its model).
    return forward_kinematics(m, d, sim.q()).translation().z() - sim.object_pose(id).translation().z();
  };
  double width = 0;
  hold(20, 0.0, &width);  // a static block: the fingers stop at its faces
  EXPECT_NEAR(width, 0.05, 1e-3);
  EXPECT_LT(hold(20, 0.6, nullptr), 0.005);  // held
  EXPECT_GT(hold(2, 0.6, nullptr), 0.05);    // slips out
  // Nothing between them: fully closed.
  PandaSim empty(panda_description());
  empty.set_arm_state(ready(), JointVector::Zero());
  empty.set_finger_position(0.04);
  empty.set_gripper_target(0.0, 20);
  for (int k = 0; k < 1000; ++k) {
    empty.apply_arm_torque(gravity_torques(m, d, empty.q()));
    empty.step();
  }
  EXPECT_LT(empty.finger_position(), 1e-3);
}

TEST(Scene, PaperSceneLiesAroundTheTrajectoryAndRoundTripsThroughJson) {
  Trajectory t = min_jerk_move({0.45, -0.25, 0.20}, {0.45, 0.20, 0.28}, 4.0);
  for (auto& s : t.samples) s.gripper = (s.t > 0.5 && s.t < 3.0) ? 1 : 0;
  const Scene scene = paper_scene(t);
  EXPECT_EQ(scene.payload, "sponge");
  const auto release = std::find_if(t.samples.begin() + 60, t.samples.end(), [](auto& s) { return s.gripper < 0.5; });
  const Eigen::Vector3d below_release(release->position.x(), release->position.y(), 0.05);
  EXPECT_TRUE(scene.goal.contains(below_release));
  EXPECT_FALSE(scene.goal.contains(Eigen::Vector3d(0.45, -0.25, 0.05)));
  const Scene back = scene_from_json(nlohmann::json::parse(scene_to_json(scene).dump()));
  ASSERT_EQ(back.objects.size(), scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_EQ(back.objects[i].name, scene.objects[i].name);
    EXPECT_LT((back.objects[i].pose.matrix() - scene.objects[i].pose.matrix()).norm(), 1e-12);
    EXPECT_LT((back.objects[i].half_extents - scene.objects[i].half_extents).norm(), 1e-12);
  }
  // Nothing to pick: a clear error naming the trajectory.
  Trajectory open = t;
  for (auto& s : open.samples) s.gripper = 0;
  try {
    paper_scene(open);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trajectory");
  }
}

TEST(Scene, BadSceneFilesNameTheField) {
  const auto field_of = [](const char* text) {
    try {
      scene_from_json(nlohmann::json::parse(text));
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(field_of(R"({"kind":"scene","schema_version":1,"objects":[{"name":"a","size":[0.1,-1,0.1],"position":[0,0,0]}],
                         "payload":"a","goal":{"position":[0,0,0],"size":[1,1,1]}})"),
            "objects[0].size");
  EXPECT_EQ(field_of(R"({"kind":"scene","schema_version":1,"objects":[{"name":"a","size":[0.1,0.1,0.1],"position":[0,0,0]}],
                         "payload":"a","goal":{"position":[0,0,0],"size":[1,1,1]}})"),
            "payload");  // a static object cannot be the payload
  EXPECT_EQ(field_of(R"({"kind":"scene","schema_version":1,"objects":[{"name":"a","shape":"cone","size":[0.1,0.1,0.1],
                         "position":[0,0,0],"mass":1}],"payload":"a","goal":{"position":[0,0,0],"size":[1,1,1]}})"),
            "objects[0].shape");
  EXPECT_EQ(field_of(R"({"kind":"scene","schema_version":1,"objects":[{"name":"a","size":[0.1,0.1,0.1],
                         "position":[0,0,0],"mass":1,"friction":-2}],"payload":"a","goal":{"position":[0,0,0],"size":[1,1,1]}})"),
            "objects[0].friction");
}

}  // namespace
}  // namespace mimic::sim
