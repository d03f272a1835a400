#include "robot/arm_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mimic::robot {

namespace {

using Type = JointDescription::Type;

// Steiner's term: the inertia of a point mass m at c about the origin.
Eigen::Matrix3d parallel_axis_term(double m, const Eigen::Vector3d& c) {
  return m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

ArmModel ArmModel::from_description(const RobotDescription& d, std::string_view base, std::string_view tool) {
  const int base_link = d.link(base), tool_link = d.link(tool);
  if (base_link < 0) throw std::runtime_error("robot model: no link " + std::string(base));
  if (tool_link < 0) throw std::runtime_error("robot model: no link " + std::string(tool));

  // The joints from the base to the tool.
  std::vector<int> path;
  for (int l = tool_link; l != base_link;) {
    const int j = d.links[l].parent_joint;
    if (j < 0) throw std::runtime_error("robot model: " + std::string(tool) + " is not below " + std::string(base));
    path.insert(path.begin(), j);
    l = d.joints[j].parent_link;
  }
  std::vector<int> body_of_joint(d.joints.size(), -1);
  int bodies = 0;
  for (int j : path) {
    if (d.joints[j].type == Type::prismatic)
      throw std::runtime_error("robot model: prismatic joint " + d.joints[j].name + " on the arm chain");
    if (d.joints[j].type == Type::revolute) {
      if (bodies == kArmDof) throw std::runtime_error("robot model: more than 7 joints from base to tool");
      body_of_joint[j] = bodies++;
    }
  }
  if (bodies != kArmDof) throw std::runtime_error("robot model: the chain has " + std::to_string(bodies) + " joints, not 7");

  ArmModel m;
  // Each link's owning body and its pose in that body's frame (other joints frozen at zero).
  std::vector<int> owner(d.links.size(), -2);
  std::vector<Eigen::Isometry3d> in_owner(d.links.size(), Eigen::Isometry3d::Identity());
  owner[base_link] = -1;
  std::vector<double> mass(kArmDof, 0);
  std::vector<Eigen::Vector3d> moment(kArmDof, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> inertia_at_origin(kArmDof, Eigen::Matrix3d::Zero());
  for (std::size_t l = 0; l < d.links.size(); ++l) {
    const int j = d.links[l].parent_joint;
    if (j >= 0 && owner[d.joints[j].parent_link] != -2) {
      const int parent = d.joints[j].parent_link;
      if (body_of_joint[j] >= 0) {
        const int b = body_of_joint[j];
        owner[l] = b;
        m.bodies[b].joint_origin = in_owner[parent] * d.joints[j].origin;
        m.bodies[b].axis = d.joints[j].axis;
        m.lower[b] = d.joints[j].lower;
        m.upper[b] = d.joints[j].upper;
        m.max_velocity[b] = d.joints[j].max_velocity;
        m.max_effort[b] = d.joints[j].max_effort;
        m.joint_index[b] = j;
      } else {
        owner[l] = owner[parent];
        in_owner[l] = in_owner[parent] * d.joints[j].origin;
      }
    }
    const int b = owner[l];
    if (b < 0 || !d.links[l].inertial) continue;
    const Inertial& in = *d.links[l].inertial;
    const Eigen::Matrix3d r = in_owner[l].linear();
    const Eigen::Vector3d c = in_owner[l] * in.com;
    mass[b] += in.mass;
    moment[b] += in.mass * c;
    inertia_at_origin[b] += r * in.inertia * r.transpose() + parallel_axis_term(in.mass, c);
  }
  if (owner[tool_link] != kArmDof - 1) throw std::runtime_error("robot model: the tool is not on the last body");
  m.tool_in_last = in_owner[tool_link];
  for (int b = 0; b < kArmDof; ++b) {
    if (mass[b] <= 0) throw std::runtime_error("robot model: body " + std::to_string(b + 1) + " has no mass");
    m.bodies[b].mass = mass[b];
    m.bodies[b].com = moment[b] / mass[b];
    m.bodies[b].inertia = inertia_at_origin[b] - parallel_axis_term(mass[b], m.bodies[b].com);
  }
  return m;
}

const ArmModel& ArmModel::panda() {
  static const ArmModel m = from_description(panda_description(), "panda_link0", "panda_tcp");
  return m;
}

const Eigen::Isometry3d& forward_kinematics(const ArmModel& m, ArmData& d, const JointVector& q) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < kArmDof; ++i) {
    const ArmBody& b = m.bodies[i];
    p += r * b.joint_origin.translation();
    const Eigen::Matrix3d ro = r * b.joint_origin.linear();
    if (b.axis == Eigen::Vector3d::UnitZ()) {  // (every Panda joint) R Rz(q): two columns turned
      const double c = std::cos(q[i]), s = std::sin(q[i]);
      r.col(0) = c * ro.col(0) + s * ro.col(1);
      r.col(1) = c * ro.col(1) - s * ro.col(0);
      r.col(2) = ro.col(2);
    } else {
      r = ro * Eigen::AngleAxisd(q[i], b.axis).toRotationMatrix();
    }
    d.frames[i].linear() = r;
    d.frames[i].translation() = p;
    d.frames[i].makeAffine();
  }
  d.tool = d.frames[kArmDof - 1] * m.tool_in_last;
  return d.tool;
}

const Jacobian& tool_jacobian(const ArmModel& m, ArmData& d) {
  const Eigen::Vector3d p = d.tool.translation();
  for (int i = 0; i < kArmDof; ++i) {
    const Eigen::Vector3d z = d.frames[i].linear() * m.bodies[i].axis;
    d.jacobian.col(i).head<3>() = z.cross(p - d.frames[i].translation());
    d.jacobian.col(i).tail<3>() = z;
  }
  return d.jacobian;
}

namespace {

// Each body's rotation relative to its parent at q: computed once per configuration, shared by
// the several Newton-Euler passes a control tick makes (the mass matrix alone takes seven).
void set_configuration(const ArmModel& m, ArmData& d, const JointVector& q) {
  for (int i = 0; i < kArmDof; ++i) {
    const ArmBody& b = m.bodies[i];
    if (b.axis == Eigen::Vector3d::UnitZ()) {
      const Eigen::Matrix3d& o = b.joint_origin.linear();
      const double c = std::cos(q[i]), s = std::sin(q[i]);
      d.rotation[i].col(0) = c * o.col(0) + s * o.col(1);
      d.rotation[i].col(1) = c * o.col(1) - s * o.col(0);
      d.rotation[i].col(2) = o.col(2);
    } else {
      d.rotation[i] = b.joint_origin.linear() * Eigen::AngleAxisd(q[i], b.axis).toRotationMatrix();
    }
  }
}

JointVector newton_euler(const ArmModel& m, ArmData& d, const JointVector& qd, const JointVector& qdd, double g) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), wd = Eigen::Vector3d::Zero(), a(0, 0, g);  // gravity as base acceleration
  for (int i = 0; i < kArmDof; ++i) {
    const ArmBody& b = m.bodies[i];
    const Eigen::Vector3d& p = b.joint_origin.translation();
    const Eigen::Matrix3d rt = d.rotation[i].transpose();
    const Eigen::Vector3d a_next = rt * (a + wd.cross(p) + w.cross(w.cross(p)));
    const Eigen::Vector3d w_in = rt * w;
    d.omega[i] = w_in + b.axis * qd[i];
    d.omega_dot[i] = rt * wd + w_in.cross(b.axis * qd[i]) + b.axis * qdd[i];
    d.accel[i] = a_next;
    w = d.omega[i];
    wd = d.omega_dot[i];
    a = a_next;
    const Eigen::Vector3d ac = a + wd.cross(b.com) + w.cross(w.cross(b.com));
    d.force[i] = b.mass * ac;
    d.torque[i] = b.inertia * wd + w.cross(b.inertia * w);
  }
  JointVector tau;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (int i = kArmDof - 1; i >= 0; --i) {
    Eigen::Vector3d f_child = Eigen::Vector3d::Zero(), n_child = Eigen::Vector3d::Zero(), p_child = Eigen::Vector3d::Zero();
    if (i + 1 < kArmDof) {
      f_child = d.rotation[i + 1] * f;
      n_child = d.rotation[i + 1] * n;
      p_child = m.bodies[i + 1].joint_origin.translation();
    }
    const ArmBody& b = m.bodies[i];
    n = d.torque[i] + n_child + b.com.cross(d.force[i]) + p_child.cross(f_child);
    f = d.force[i] + f_child;
    tau[i] = n.dot(b.axis);
  }
  return tau;
}

}  // namespace

JointVector inverse_dynamics(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd,
                             const JointVector& qdd, double g) {
  set_configuration(m, d, q);
  return newton_euler(m, d, qd, qdd, g);
}

void split_inverse_dynamics(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd, const JointVector& qdd,
                            JointVector& gravity, JointVector& motion, double g) {
  set_configuration(m, d, q);
  gravity = newton_euler(m, d, JointVector::Zero(), JointVector::Zero(), g);
  motion = newton_euler(m, d, qd, qdd, 0.0);
}

Vector6 tool_bias_acceleration(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd) {
  set_configuration(m, d, q);
  newton_euler(m, d, qd, JointVector::Zero(), 0.0);  // the bodies' accelerations at qdd = 0
  const int last = kArmDof - 1;
  const Eigen::Vector3d r = m.tool_in_last.translation(), w = d.omega[last], wd = d.omega_dot[last];
  const Eigen::Vector3d a = d.accel[last] + wd.cross(r) + w.cross(w.cross(r));
  const Eigen::Matrix3d& world = d.frames[last].linear();
  Vector6 out;
  out << world * a, world * wd;
  return out;
}

JointVector gravity_torques(const ArmModel& m, ArmData& d, const JointVector& q, double g) {
  return inverse_dynamics(m, d, q, JointVector::Zero(), JointVector::Zero(), g);
}

JointVector coriolis_torques(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd) {
  return inverse_dynamics(m, d, q, qd, JointVector::Zero(), 0.0);
}

JointMatrix mass_matrix(const ArmModel& m, ArmData& d, const JointVector& q) {
  // Column j is the torque that unit acceleration of joint j needs, without velocity or gravity.
  set_configuration(m, d, q);
  JointMatrix mm;
  for (int j = 0; j < kArmDof; ++j) mm.col(j) = newton_euler(m, d, JointVector::Zero(), JointVector::Unit(j), 0.0);
  return 0.5 * (mm + mm.transpose());
}

}  // namespace mimic::robot
