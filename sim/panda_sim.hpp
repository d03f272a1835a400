#pragma once
// The simulated Panda in Bullet (double precision, btMultiBody, 1 kHz): the robot built from its
// RobotDescription (link frames at each CoM along the inertia's principal axes, as Bullet needs),
// joint limits, the fingers coupled by a gear constraint and driven by a force-limited motor, and
// the scene's rigid objects. Bullet's defaults that distort torque control are turned off (link
// damping, sleeping); docs/simulator.md ("Bullet settings") says which pitfalls each avoids.
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "robot/arm_model.hpp"
#include "robot/robot_description.hpp"

namespace mimic::sim {

// The robot's description and model (robot/), by their names here.
using robot::RobotDescription;
using robot::JointVector;
using robot::kArmDof;

struct SimOptions {
  double time_step = 0.001;     // s
  int solver_iterations = 30;
  bool freeze_fingers = false;  // fingers welded to the hand (an arm-only plant, for model tests)
  bool gravity = true;
};

// A box or an upright cylinder (radius half_extents.x, half height half_extents.z).
struct SceneObject {
  enum class Shape { box, cylinder, sphere };  // sphere: radius half_extents.x()
  std::string name;
  Shape shape = Shape::box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Constant(0.05);
  double mass = 0;  // 0: static
  double friction = 0.8, spinning_friction = 0.0, rolling_friction = 0.0;
  double contact_stiffness = 0, contact_damping = 0;  // 0: Bullet's rigid contact
  bool obstacle = true;  // counted in the robot's distance to obstacles
};

class PandaSim {
 public:
  PandaSim(const RobotDescription& robot, const SimOptions& options = {});
  ~PandaSim();
  PandaSim(const PandaSim&) = delete;
  PandaSim& operator=(const PandaSim&) = delete;

  int add_object(const SceneObject& object);  // returns its id
  Eigen::Isometry3d object_pose(int id) const;
  Eigen::Vector3d object_velocity(int id) const;

  void set_arm_state(const JointVector& q, const JointVector& qd);
  void set_finger_position(double each);  // both fingers, m from the centre
  JointVector q() const;
  JointVector qd() const;
  double finger_position() const;  // the first finger's joint position

  // Torques for the next step only (Bullet clears them after each step).
  void apply_arm_torque(const JointVector& tau);
  // The Franka Hand's fingers (robot/panda.urdf): each opens this far from the centre, and moves
  // at this speed by default.
  static constexpr double kFingerOpen = 0.04;   // m per finger
  static constexpr double kFingerSpeed = 0.1;   // m/s
  // Fingers move toward `each` at up to `speed` m/s, pushing with at most `max_force` N.
  void set_gripper_target(double each, double max_force, double speed = kFingerSpeed);
  void step();
  double time() const { return time_; }
  double time_step() const { return options_.time_step; }

  // Smallest distance between the robot's collision shapes and any obstacle object, m
  // (negative when penetrating); +inf without obstacles.
  double distance_to_obstacles() const;
  // The same for one object (obstacle or not).
  double distance_to_object(int id) const;
  // Between two objects (a held payload and an obstacle), m, negative when penetrating.
  double distance_between_objects(int a, int b) const;

 private:
  double distance_below(int id, double bound) const;
  struct World;
  std::unique_ptr<World> w_;
  SimOptions options_;
  double time_ = 0;
};

}  // namespace mimic::sim
