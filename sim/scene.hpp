#pragma once
// Task scenes: the rigid objects around the robot, the payload to move and the region it must
// end in. A scene is a JSON file (schema/scene.schema.json), or the paper's task built around a
// trajectory: the sponge where the trajectory closes the gripper, the box where it opens it.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/trajectory.hpp"
#include "sim/panda_sim.hpp"

namespace mimic::sim {

struct GoalRegion {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the box's floor centre on the table
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // the inside, z from the pose up: [0, 2 hz]
  bool contains(const Eigen::Vector3d& p) const;
};

struct Scene {
  std::vector<SceneObject> objects;
  std::string payload;  // the object the task moves (not an obstacle)
  GoalRegion goal;      // where it must end
  bool held = false;    // the task ends with the payload in the gripper (the goal is around it)
};

// The paper's task for a TCP trajectory (positions in the robot's base frame, table top z = 0):
// a sponge 9 x 6 x 4 cm (soft contact, friction 1) lying on a stand so that the pads close on its
// middle, its long side along the TCP's x (the hand's fingers) when the gripper closes; a cup
// (8 cm across, 12 cm high) midway under the carry; a box (inside 12 x 20 cm, walls 17 cm)
// under the point where the gripper opens, its floor sloped 50 deg and falling away from the
// robot, so the robot never reaches back toward its base (docs/simulator.md, "The paper scene"). Throws when the
// trajectory never closes and then opens the gripper.
Scene paper_scene(const Trajectory& trajectory);

Scene scene_from_json(const nlohmann::json& j);  // throws InputError naming the field
nlohmann::json scene_to_json(const Scene& s);

}  // namespace mimic::sim
