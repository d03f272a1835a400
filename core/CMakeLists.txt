# core: value types, geometry conventions and JSON codecs. No I/O.
add_library(mimic_core
  rotation.cpp
  camera.cpp
  hand_track.cpp
  learn_params.cpp
  json_reader.cpp
  json_text.cpp
  json_params.cpp
  json_skill.cpp
  json_hand_track.cpp
  json_hands.cpp
  json_trajectory.cpp
  json_demonstration.cpp
  csv.cpp
  demonstration_csv.cpp
  trajectory_writer.cpp
  svg_plot.cpp
  pose_plot.cpp
  obstacle.cpp
  obstacle_distance.cpp
  json_obstacle.cpp
  gripper_shape.cpp
  build_info.cpp)
mimic_export_headers(mimic_core core)
target_link_libraries(mimic_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# The version and build type, for build_info.cpp alone (a new version recompiles one file).
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "MIMIC_VERSION=\"${PROJECT_VERSION}\";MIMIC_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
mimic_warnings(mimic_core)
