#pragma once
// A robot as its URDF describes it (links, joints, inertials, simple collision shapes), parsed
// once with urdfdom. The simulator's Bullet multibody and the controller's model are both built
// from this one description, so the plant and the model cannot drift apart.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mimic::robot {

struct Inertial {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();        // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // about the CoM, link-frame axes
};

// URDF <box>, <sphere>, and <cylinder>; a cylinder is simulated as a capsule with the same radius
// whose straight part is the cylinder's length (capsules collide smoothly and cheaply).
struct CollisionShape {
  enum class Kind { box, sphere, capsule };
  Kind kind = Kind::box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame; capsule along z
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();    // box
  double radius = 0;                                         // sphere, capsule
  double length = 0;                                         // capsule: between the cap centres
};

struct LinkDescription {
  std::string name;
  std::optional<Inertial> inertial;  // none: a massless frame (flange, TCP)
  std::vector<CollisionShape> shapes;
  int parent_joint = -1;             // -1 for the root
};

struct JointDescription {
  enum class Type { revolute, prismatic, fixed };
  std::string name;
  Type type = Type::fixed;
  int parent_link = -1, child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame at q = 0, in the parent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // in the child frame, unit
  double lower = 0, upper = 0, max_velocity = 0, max_effort = 0;
  int mimics = -1;  // the joint whose position this one copies (URDF <mimic>, multiplier 1)
};

struct RobotDescription {
  std::string name;
  std::vector<LinkDescription> links;    // links[0] is the root
  std::vector<JointDescription> joints;  // parents before children
  int link(std::string_view name) const;    // -1 when absent
  int joint(std::string_view name) const;
};

// Throws std::runtime_error naming the element and the reason (mesh geometry, a loop, ...).
RobotDescription parse_urdf(const std::string& xml);

// The Panda of robot/panda.urdf, compiled into the binary (one description wherever mimic runs).
const std::string& panda_urdf();
const RobotDescription& panda_description();

}  // namespace mimic::robot
