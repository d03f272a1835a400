#pragma once
// A request's obstacles (core/obstacles/obstacle.hpp) in a simulated scene: each a fixed object of its own
// shape, counted in the robot's distance to obstacles, so a run measures the clearance the
// request asked for (docs/obstacles.md).
#include <vector>

#include "core/obstacles/obstacle.hpp"
#include "sim/scene.hpp"

namespace mimic::sim {

SceneObject scene_object(const Obstacle& o, const std::string& name);
// Adds them to the scene (named by their names, else obstacle_i).
void add_obstacles(Scene& scene, const std::vector<Obstacle>& obstacles);

}  // namespace mimic::sim
