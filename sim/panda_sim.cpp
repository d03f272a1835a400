#include "sim/panda_sim.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mimic::sim {
using namespace mimic::robot;  // the model, the description, the inverse kinematics (robot/)

namespace {

using Type = JointDescription::Type;

btVector3 bt_vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btMatrix3x3 bt_mat(const Eigen::Matrix3d& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}
btTransform bt_pose(const Eigen::Isometry3d& t) { return btTransform(bt_mat(t.linear()), bt_vec(t.translation())); }
Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = b[r][c];
  out.translation() = eig(t.getOrigin());
  return out;
}
btQuaternion bt_quat(const Eigen::Matrix3d& m) {
  const Eigen::Quaterniond q(m);
  return {q.x(), q.y(), q.z(), q.w()};
}

// A link's Bullet frame: its CoM, along the principal axes of its inertia (det +1).
struct PrincipalFrame {
  Eigen::Isometry3d in_link = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};

PrincipalFrame principal_frame(const Inertial& in) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(in.inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  PrincipalFrame f;
  f.in_link.linear() = axes;
  f.in_link.translation() = in.com;
  f.moments = eig.eigenvalues().cwiseMax(1e-9);
  return f;
}

}  // namespace

struct PandaSim::World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  // Joint limits, in the solver only while a joint is near one: 18 rows fewer on most steps
  // (a third of the multibody rows of a grasp).
  struct Limit {
    int link;
    double lower, upper;
    std::unique_ptr<btMultiBodyJointLimitConstraint> constraint;
    bool armed = false;
  };
  std::vector<Limit> limits;
  std::vector<std::unique_ptr<btRigidBody>> objects;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<bool> obstacle;
  std::array<int, kArmDof> arm_link{};
  std::vector<int> finger_links;
  std::vector<btMultiBodyJointMotor*> finger_motors;
  double finger_target = 0, finger_force = 0, finger_speed = PandaSim::kFingerSpeed;
  // The robot's convex pieces, for distances: collider and its compound child.
  struct Piece {
    const btCollisionObject* object;
    const btConvexShape* shape;
    btTransform local;
  };
  std::vector<Piece> robot_pieces;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;

  ~World() {
    if (!world) return;
    for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
    for (auto& l : limits)
      if (l.armed) world->removeMultiBodyConstraint(l.constraint.get());
    for (auto& o : objects) world->removeRigidBody(o.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    if (body) world->removeMultiBody(body.get());
  }
};

PandaSim::PandaSim(const RobotDescription& robot, const SimOptions& options)
    : w_(std::make_unique<World>()), options_(options) {
  World& w = *w_;
  w.world = std::make_unique<btMultiBodyDynamicsWorld>(&w.dispatcher, &w.broadphase, &w.solver, &w.config);
  w.world->setGravity(btVector3(0, 0, options.gravity ? -9.81 : 0));
  w.world->getSolverInfo().m_numIterations = options.solver_iterations;
  w.world->getSolverInfo().m_leastSquaresResidualThreshold = 1e-7;  // stop early once converged (as PyBullet)

  // The arm's joints, found the way the controller's model finds them, in this description.
  const ArmModel arm = ArmModel::from_description(robot, robot.links.front().name, "panda_tcp");
  const std::size_t n = robot.links.size();
  // Which Bullet link each description link belongs to (massless links merge into their parent)
  // and its pose in that link's description frame.
  std::vector<int> bullet_of(n, -1);
  std::vector<Eigen::Isometry3d> in_owner(n, Eigen::Isometry3d::Identity());
  std::vector<PrincipalFrame> frames;  // per Bullet link
  std::vector<int> owner_link;         // per Bullet link: its description link
  struct Setup {
    int link, parent_bullet, joint;
    Eigen::Isometry3d origin;  // joint frame in the parent owner's description frame
  };
  std::vector<Setup> setups;
  for (std::size_t l = 1; l < n; ++l) {
    const int j = robot.links[l].parent_joint;
    const JointDescription& jd = robot.joints[j];
    const int parent = jd.parent_link;
    const bool massive = robot.links[l].inertial.has_value();
    Type type = jd.type;
    if (options.freeze_fingers && type == Type::prismatic) type = Type::fixed;
    if (!massive) {
      if (type != Type::fixed) throw std::runtime_error("simulator: moving joint " + jd.name + " to a massless link");
      bullet_of[l] = bullet_of[parent];
      in_owner[l] = in_owner[parent] * jd.origin;
      continue;
    }
    bullet_of[l] = static_cast<int>(setups.size());
    setups.push_back({static_cast<int>(l), bullet_of[parent], j, in_owner[parent] * jd.origin});
    frames.push_back(principal_frame(*robot.links[l].inertial));
    owner_link.push_back(static_cast<int>(l));
  }

  const int links = static_cast<int>(setups.size());
  w.body = std::make_unique<btMultiBody>(links, 0.0, btVector3(0, 0, 0), /*fixedBase=*/true, /*canSleep=*/false);
  btMultiBody& mb = *w.body;
  mb.setBaseWorldTransform(btTransform::getIdentity());
  for (int i = 0; i < links; ++i) {
    const Setup& s = setups[i];
    const JointDescription& jd = robot.joints[s.joint];
    const Inertial& in = *robot.links[s.link].inertial;
    const PrincipalFrame& child = frames[i];
    const Eigen::Isometry3d parent = s.parent_bullet < 0 ? Eigen::Isometry3d::Identity() : frames[s.parent_bullet].in_link;
    const Eigen::Matrix3d rel = parent.linear().transpose() * s.origin.linear() * child.in_link.linear();
    const btQuaternion rot_parent_to_this = bt_quat(rel.transpose());
    const btVector3 parent_com_to_pivot = bt_vec(parent.linear().transpose() * (s.origin.translation() - parent.translation()));
    const btVector3 pivot_to_com = bt_vec(child.in_link.linear().transpose() * child.in_link.translation());
    const btVector3 axis = bt_vec(child.in_link.linear().transpose() * jd.axis);
    Type type = jd.type;
    if (options.freeze_fingers && type == Type::prismatic) type = Type::fixed;
    switch (type) {
      case Type::revolute:
        mb.setupRevolute(i, in.mass, bt_vec(child.moments), s.parent_bullet, rot_parent_to_this, axis, parent_com_to_pivot,
                         pivot_to_com, true);
        break;
      case Type::prismatic:
        mb.setupPrismatic(i, in.mass, bt_vec(child.moments), s.parent_bullet, rot_parent_to_this, axis, parent_com_to_pivot,
                          pivot_to_com, true);
        break;
      case Type::fixed:
        mb.setupFixed(i, in.mass, bt_vec(child.moments), s.parent_bullet, rot_parent_to_this, parent_com_to_pivot, pivot_to_com);
        break;
    }
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setUseGyroTerm(true);
  mb.setHasSelfCollision(false);
  w.world->addMultiBody(&mb);

  for (int b = 0; b < kArmDof; ++b) {
    const int l = robot.joints[arm.joint_index[b]].child_link;
    w.arm_link[b] = bullet_of[l];
  }

  // Colliders: every description link's shapes on its Bullet link, in the CoM/principal frame.
  std::vector<btCompoundShape*> compounds(links + 1, nullptr);  // [0] base
  const auto compound_for = [&](int bullet_link) {
    btCompoundShape*& c = compounds[bullet_link + 1];
    if (!c) {
      w.shapes.push_back(std::make_unique<btCompoundShape>());
      c = static_cast<btCompoundShape*>(w.shapes.back().get());
    }
    return c;
  };
  for (std::size_t l = 0; l < n; ++l) {
    const int b = bullet_of[l];
    const Eigen::Isometry3d& link_in_owner = in_owner[l];  // identity for a massive link itself
    const Eigen::Isometry3d owner_frame = b < 0 ? Eigen::Isometry3d::Identity() : frames[b].in_link;
    for (const CollisionShape& s : robot.links[l].shapes) {
      switch (s.kind) {
        case CollisionShape::Kind::box: w.shapes.push_back(std::make_unique<btBoxShape>(bt_vec(s.half_extents))); break;
        case CollisionShape::Kind::sphere: w.shapes.push_back(std::make_unique<btSphereShape>(s.radius)); break;
        case CollisionShape::Kind::capsule: w.shapes.push_back(std::make_unique<btCapsuleShapeZ>(s.radius, s.length)); break;
      }
      btCollisionShape* piece = w.shapes.back().get();  // before compound_for, which may add the compound
      compound_for(b)->addChildShape(bt_pose(owner_frame.inverse() * link_in_owner * s.origin), piece);
    }
  }
  for (int b = -1; b < links; ++b) {
    btCompoundShape* c = compounds[b + 1];
    if (!c) continue;
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, b);
    col->setCollisionShape(c);
    col->setFriction(1.0);
    col->setSpinningFriction(0.001);
    const bool finger = b >= 0 && robot.joints[robot.links[owner_link[b]].parent_joint].type == Type::prismatic;
    if (finger) col->setContactStiffnessAndDamping(3e4, 1e3);  // rubber pads
    w.world->addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (b < 0) mb.setBaseCollider(col.get());
    else mb.getLink(b).m_collider = col.get();
    // The fixed base sits on the table; its distance to obstacles says nothing.
    for (int k = 0; b >= 0 && k < c->getNumChildShapes(); ++k)
      w.robot_pieces.push_back({col.get(), static_cast<const btConvexShape*>(c->getChildShape(k)), c->getChildTransform(k)});
    w.colliders.push_back(std::move(col));
  }

  // Joint limits, the finger gear and motors.
  for (int i = 0; i < links; ++i) {
    const JointDescription& jd = robot.joints[setups[i].joint];
    const bool moving = mb.getLink(i).m_jointType == btMultibodyLink::eRevolute ||
                        mb.getLink(i).m_jointType == btMultibodyLink::ePrismatic;
    if (!moving) continue;
    w.limits.push_back({i, jd.lower, jd.upper, std::make_unique<btMultiBodyJointLimitConstraint>(&mb, i, jd.lower, jd.upper)});
    w.limits.back().constraint->finalizeMultiDof();
    if (jd.type == Type::prismatic) {
      w.finger_links.push_back(i);
      auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, i, 0, 0.0, 0.0);
      w.finger_motors.push_back(motor.get());
      w.constraints.push_back(std::move(motor));
    }
    if (jd.mimics >= 0) {
      const int source = bullet_of[robot.joints[jd.mimics].child_link];
      auto gear = std::make_unique<btMultiBodyGearConstraint>(&mb, source, &mb, i, btVector3(0, 0, 0), btVector3(0, 0, 0),
                                                              btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      gear->setGearRatio(-1);
      gear->setErp(0.2);
      w.constraints.push_back(std::move(gear));
    }
  }
  for (auto& c : w.constraints) {
    c->finalizeMultiDof();
    w.world->addMultiBodyConstraint(c.get());
  }
  set_arm_state(JointVector::Zero(), JointVector::Zero());
}

PandaSim::~PandaSim() = default;

int PandaSim::add_object(const SceneObject& o) {
  World& w = *w_;
  if (o.shape == SceneObject::Shape::box) w.shapes.push_back(std::make_unique<btBoxShape>(bt_vec(o.half_extents)));
  else if (o.shape == SceneObject::Shape::sphere) w.shapes.push_back(std::make_unique<btSphereShape>(o.half_extents.x()));
  else w.shapes.push_back(std::make_unique<btCylinderShapeZ>(btVector3(o.half_extents.x(), o.half_extents.x(), o.half_extents.z())));
  btCollisionShape* shape = w.shapes.back().get();
  btVector3 inertia(0, 0, 0);
  if (o.mass > 0) shape->calculateLocalInertia(o.mass, inertia);
  w.motion_states.push_back(std::make_unique<btDefaultMotionState>(bt_pose(o.pose)));
  btRigidBody::btRigidBodyConstructionInfo info(o.mass, w.motion_states.back().get(), shape, inertia);
  info.m_friction = o.friction;
  info.m_spinningFriction = o.spinning_friction;
  info.m_rollingFriction = o.rolling_friction;
  info.m_restitution = 0;
  auto body = std::make_unique<btRigidBody>(info);
  if (o.contact_stiffness > 0) body->setContactStiffnessAndDamping(o.contact_stiffness, o.contact_damping);
  if (o.mass > 0) body->setActivationState(DISABLE_DEACTIVATION);
  w.world->addRigidBody(body.get());
  w.objects.push_back(std::move(body));
  w.obstacle.push_back(o.obstacle);
  return static_cast<int>(w.objects.size()) - 1;
}

Eigen::Isometry3d PandaSim::object_pose(int id) const { return eig(w_->objects.at(id)->getWorldTransform()); }
Eigen::Vector3d PandaSim::object_velocity(int id) const { return eig(w_->objects.at(id)->getLinearVelocity()); }

void PandaSim::set_arm_state(const JointVector& q, const JointVector& qd) {
  btMultiBody& mb = *w_->body;
  for (int i = 0; i < kArmDof; ++i) {
    mb.setJointPos(w_->arm_link[i], q[i]);
    mb.setJointVel(w_->arm_link[i], qd[i]);
  }
  mb.forwardKinematics(w_->scratch_q, w_->scratch_m);
  mb.updateCollisionObjectWorldTransforms(w_->scratch_q, w_->scratch_m);
}

void PandaSim::set_finger_position(double each) {
  btMultiBody& mb = *w_->body;
  for (int l : w_->finger_links) {
    mb.setJointPos(l, each);
    mb.setJointVel(l, 0);
  }
  w_->finger_target = each;
  mb.forwardKinematics(w_->scratch_q, w_->scratch_m);
  mb.updateCollisionObjectWorldTransforms(w_->scratch_q, w_->scratch_m);
}

JointVector PandaSim::q() const {
  JointVector q;
  for (int i = 0; i < kArmDof; ++i) q[i] = w_->body->getJointPos(w_->arm_link[i]);
  return q;
}

JointVector PandaSim::qd() const {
  JointVector qd;
  for (int i = 0; i < kArmDof; ++i) qd[i] = w_->body->getJointVel(w_->arm_link[i]);
  return qd;
}

double PandaSim::finger_position() const {
  return w_->finger_links.empty() ? 0.0 : w_->body->getJointPos(w_->finger_links.front());
}

void PandaSim::apply_arm_torque(const JointVector& tau) {
  for (int i = 0; i < kArmDof; ++i) w_->body->addJointTorque(w_->arm_link[i], tau[i]);
}

void PandaSim::set_gripper_target(double each, double max_force, double speed) {
  w_->finger_target = each;
  w_->finger_force = max_force;
  w_->finger_speed = speed;
}

void PandaSim::step() {
  World& w = *w_;
  // Arm a limit within 0.1 rad (or m) of it, disarm it past 0.15: at the Panda's top joint speed
  // (2.6 rad/s) a joint moves 0.003 rad per step.
  for (auto& l : w.limits) {
    const double q = w.body->getJointPos(l.link), margin = std::min(q - l.lower, l.upper - q);
    const double span = l.upper - l.lower, arm = std::min(0.1, 0.25 * span), disarm = std::min(0.15, 0.4 * span);
    if (!l.armed && margin < arm) {
      w.world->addMultiBodyConstraint(l.constraint.get());
      l.armed = true;
    } else if (l.armed && margin > disarm) {
      w.world->removeMultiBodyConstraint(l.constraint.get());
      l.armed = false;
    }
  }
  // A velocity servo toward the target, its impulse limited to force x dt: a force-limited grip.
  for (std::size_t k = 0; k < w.finger_motors.size(); ++k) {
    const double error = w.finger_target - w.body->getJointPos(w.finger_links[k]);
    const double v = std::clamp(20.0 * error, -w.finger_speed, w.finger_speed);
    w.finger_motors[k]->setVelocityTarget(v, 1.0);
    w.finger_motors[k]->setMaxAppliedImpulse(w.finger_force * options_.time_step);
  }
  w.world->stepSimulation(options_.time_step, 0, options_.time_step);
  time_ += options_.time_step;
}

double PandaSim::distance_to_obstacles() const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < w_->objects.size(); ++o)
    if (w_->obstacle[o]) best = std::min(best, distance_below(static_cast<int>(o), best));
  return best;
}

double PandaSim::distance_to_object(int id) const {
  return distance_below(id, std::numeric_limits<double>::infinity());
}

double PandaSim::distance_between_objects(int a, int b) const {
  const btRigidBody& x = *w_->objects.at(static_cast<std::size_t>(a));
  const btRigidBody& y = *w_->objects.at(static_cast<std::size_t>(b));
  const auto* sx = static_cast<const btConvexShape*>(x.getCollisionShape());
  const auto* sy = static_cast<const btConvexShape*>(y.getCollisionShape());
  btGjkEpaSolver2::sResults result;
  if (!btGjkEpaSolver2::SignedDistance(sx, x.getWorldTransform(), sy, y.getWorldTransform(), btVector3(1, 0, 0), result))
    return std::numeric_limits<double>::infinity();
  return static_cast<double>(result.distance - sx->getMargin() - sy->getMargin());
}

// The robot's distance to object `id`, where it is below `bound` (else at least bound).
double PandaSim::distance_below(int id, double bound) const {
  const World& w = *w_;
  double best = bound;
  const auto aabb_gap = [](const btVector3& a0, const btVector3& a1, const btVector3& b0, const btVector3& b1) {
    double g2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double d = std::max({0.0, static_cast<double>(b0[i] - a1[i]), static_cast<double>(a0[i] - b1[i])});
      g2 += d * d;
    }
    return std::sqrt(g2);
  };
  const std::size_t o = static_cast<std::size_t>(id);
  const btRigidBody& obj = *w.objects[o];
  const auto* shape = static_cast<const btConvexShape*>(obj.getCollisionShape());
  btVector3 o0, o1;
  shape->getAabb(obj.getWorldTransform(), o0, o1);
  for (const auto& piece : w.robot_pieces) {
    const btTransform a = piece.object->getWorldTransform() * piece.local;
    btVector3 p0, p1;
    piece.shape->getAabb(a, p0, p1);
    if (aabb_gap(p0, p1, o0, o1) >= best) continue;  // cannot be closer than what we have
    btGjkEpaSolver2::sResults result;
    // Signed (negative: penetration) between the shapes' cores; their margins (a capsule's
    // radius, a box's rounding) lie outside the cores.
    if (btGjkEpaSolver2::SignedDistance(piece.shape, a, shape, obj.getWorldTransform(), btVector3(1, 0, 0), result))
      best = std::min(best, static_cast<double>(result.distance - piece.shape->getMargin() - shape->getMargin()));
  }
  return best;
}

}  // namespace mimic::sim
