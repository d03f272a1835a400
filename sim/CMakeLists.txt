# sim: the simulated Franka Emika Panda (Bullet, double precision) and its controller, on the
# robot's description and model (robot/).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

add_library(mimic_sim
  panda_sim.cpp
  impedance_controller.cpp
  trajectory_target.cpp
  scene.cpp
  reflexes.cpp
  execution.cpp
  execution_output.cpp
  scene_obstacles.cpp)
mimic_export_headers(mimic_sim sim)
target_link_libraries(mimic_sim PUBLIC mimic_robot Eigen3::Eigen PkgConfig::BULLET)
mimic_warnings(mimic_sim)
