# sim: the simulated Franka Emika Panda (Bullet, double precision), its model and controller.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(urdfdom REQUIRED)

# The URDF is compiled in, so mimic finds its robot wherever it is installed.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/panda.urdf PANDA_URDF_TEXT)
configure_file(panda_urdf.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/panda_urdf.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS panda.urdf)

add_library(mimic_sim
  robot_description.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/panda_urdf.cpp
  arm_model.cpp
  panda_sim.cpp
  impedance_controller.cpp
  inverse_kinematics.cpp
  trajectory_target.cpp
  scene.cpp
  execution.cpp
  execution_output.cpp)
mimic_export_headers(mimic_sim sim)
target_include_directories(mimic_sim SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(mimic_sim PUBLIC mimic_core Eigen3::Eigen PkgConfig::BULLET PRIVATE ${urdfdom_LIBRARIES})
mimic_warnings(mimic_sim)
