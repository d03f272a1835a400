# robot: what Mimic knows of a robot, for the server, the client and the simulator alike: its
# description (URDF, compiled in), kinematics and dynamics (arm_model), inverse kinematics, its
# limits (a data file per robot), and the checks and time scaling that keep a trajectory within
# them (docs/robot.md). No Bullet, no HTTP: only core below it.
find_package(urdfdom REQUIRED)

# The robot's files are compiled in, so mimic and mimicd find their robot wherever installed.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/panda.urdf PANDA_URDF_TEXT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/panda.limits.json PANDA_LIMITS_TEXT)
configure_file(panda_files.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/panda_files.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS panda.urdf panda.limits.json)

add_library(mimic_robot
  robot_description.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/panda_files.cpp
  robot.cpp
  arm_model.cpp
  inverse_kinematics.cpp
  path_ik.cpp
  grasp_symmetry.cpp
  ease.cpp
  limit_check.cpp
  limited_trajectory.cpp
  held_grip.cpp
  gripper_shape.cpp)
mimic_export_headers(mimic_robot robot)
target_include_directories(mimic_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(mimic_robot PUBLIC mimic_core Eigen3::Eigen PRIVATE ${urdfdom_LIBRARIES})
mimic_warnings(mimic_robot)
