#include "robot/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <stdexcept>

namespace mimic::robot {

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Inertial to_inertial(const urdf::Inertial& in) {
  Inertial out;
  out.mass = in.mass;
  const Eigen::Isometry3d frame = to_isometry(in.origin);
  out.com = frame.translation();
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  out.inertia = frame.linear() * i * frame.linear().transpose();  // to link-frame axes
  return out;
}

CollisionShape to_shape(const urdf::Collision& c, const std::string& link) {
  CollisionShape s;
  s.origin = to_isometry(c.origin);
  if (!c.geometry) throw std::runtime_error("link " + link + ": a <collision> without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.kind = CollisionShape::Kind::box;
      s.half_extents = 0.5 * Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::SPHERE:
      s.kind = CollisionShape::Kind::sphere;
      s.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = CollisionShape::Kind::capsule;
      s.radius = cyl.radius;
      s.length = cyl.length;
      break;
    }
    default:
      throw std::runtime_error("link " + link + ": only box, sphere and cylinder collision shapes are supported");
  }
  return s;
}

}  // namespace

int RobotDescription::link(std::string_view n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotDescription::joint(std::string_view n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

RobotDescription parse_urdf(const std::string& xml) {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // errors are thrown, not logged
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("URDF: ") + e.what());
  }
  if (!model || !model->getRoot()) throw std::runtime_error("URDF: not a valid robot description");

  RobotDescription out;
  out.name = model->getName();
  // Depth-first from the root: every parent is numbered before its children.
  std::function<void(const urdf::Link&, int)> add = [&](const urdf::Link& link, int parent_joint) {
    LinkDescription l;
    l.name = link.name;
    l.parent_joint = parent_joint;
    if (link.inertial && link.inertial->mass > 0) l.inertial = to_inertial(*link.inertial);
    for (const auto& c : link.collision_array)
      if (c) l.shapes.push_back(to_shape(*c, link.name));
    const int index = static_cast<int>(out.links.size());
    out.links.push_back(std::move(l));
    for (const auto& j : link.child_joints) {
      JointDescription d;
      d.name = j->name;
      d.parent_link = index;
      d.origin = to_isometry(j->parent_to_joint_origin_transform);
      d.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      switch (j->type) {
        case urdf::Joint::REVOLUTE: d.type = JointDescription::Type::revolute; break;
        case urdf::Joint::PRISMATIC: d.type = JointDescription::Type::prismatic; break;
        case urdf::Joint::FIXED: d.type = JointDescription::Type::fixed; break;
        default: throw std::runtime_error("joint " + j->name + ": only revolute, prismatic and fixed joints are supported");
      }
      if (d.type != JointDescription::Type::fixed) {
        if (d.axis.norm() < 1e-9) throw std::runtime_error("joint " + j->name + ": zero axis");
        d.axis.normalize();
        if (!j->limits) throw std::runtime_error("joint " + j->name + ": no <limit>");
        d.lower = j->limits->lower;
        d.upper = j->limits->upper;
        d.max_velocity = j->limits->velocity;
        d.max_effort = j->limits->effort;
        if (!(d.lower < d.upper)) throw std::runtime_error("joint " + j->name + ": lower limit not below upper");
      }
      const int joint_index = static_cast<int>(out.joints.size());
      out.joints.push_back(d);
      const auto child = model->getLink(j->child_link_name);
      if (!child) throw std::runtime_error("joint " + j->name + ": no child link " + j->child_link_name);
      out.joints[joint_index].child_link = static_cast<int>(out.links.size());
      add(*child, joint_index);
    }
  };
  add(*model->getRoot(), -1);
  // Mimic joints, resolved by name once every joint is numbered.
  for (const auto& [name, j] : model->joints_) {
    if (!j->mimic) continue;
    if (j->mimic->multiplier != 1.0 || j->mimic->offset != 0.0)
      throw std::runtime_error("joint " + name + ": only <mimic> with multiplier 1 and offset 0 is supported");
    const int self = out.joint(name), source = out.joint(j->mimic->joint_name);
    if (source < 0) throw std::runtime_error("joint " + name + ": mimics unknown joint " + j->mimic->joint_name);
    out.joints[self].mimics = source;
  }
  return out;
}

const RobotDescription& panda_description() {
  static const RobotDescription d = parse_urdf(panda_urdf());
  return d;
}

}  // namespace mimic::robot
