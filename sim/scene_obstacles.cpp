#include "sim/scene_obstacles.hpp"

namespace mimic::sim {

SceneObject scene_object(const Obstacle& o, const std::string& name) {
  SceneObject s;
  s.name = name;
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.translation() = o.centre;
  s.mass = 0;
  s.obstacle = true;
  switch (o.shape) {
    case Obstacle::Shape::sphere:
      s.shape = SceneObject::Shape::sphere;
      s.half_extents = Vec3::Constant(o.radius);
      break;
    case Obstacle::Shape::cylinder:
      s.shape = SceneObject::Shape::cylinder;
      s.half_extents = Vec3(o.radius, o.radius, o.half_height);
      break;
    case Obstacle::Shape::box:
      s.shape = SceneObject::Shape::box;
      s.half_extents = o.half_extents;
      s.pose.linear() = Eigen::AngleAxisd(o.yaw, Vec3::UnitZ()).toRotationMatrix();
      break;
  }
  return s;
}

void add_obstacles(Scene& scene, const std::vector<Obstacle>& obstacles) {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    scene.objects.push_back(scene_object(obstacles[i], obstacles[i].name.empty() ? "obstacle_" + std::to_string(i) : obstacles[i].name));
}

}  // namespace mimic::sim
