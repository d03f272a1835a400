# core: value types, geometry conventions and codecs. No I/O. One library per folder, each
# exporting only its own headers (cmake/exports.cmake); each uses only those listed before it
# (docs/conventions.md#layers):
#   geometry (Vec3/Quat, rotations and Euler angles, the pinhole camera)
#   geometry  <-  core/ itself (the value types: demonstration, hand track, skill, trajectory...)
#   core  <-  csv (CSV cells, demonstrations and trajectories as CSV)  <-  json (the JSON codecs)
#   core  <-  plot (SVG plots of poses)
#   core  <-  obstacles (spheres, boxes, cylinders; their distances; a gripper as boxes)  <-  json
# mimic_core is all of them, for the libraries above core.
add_subdirectory(geometry)

add_library(mimic_core_values
  hand_track.cpp
  learn_params.cpp
  build_info.cpp)
mimic_export_headers(mimic_core_values core)
target_link_libraries(mimic_core_values PUBLIC mimic_core_geometry)
# The version and build type, for build_info.cpp alone (a new version recompiles one file).
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "MIMIC_VERSION=\"${PROJECT_VERSION}\";MIMIC_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
mimic_warnings(mimic_core_values)

add_subdirectory(obstacles)
add_subdirectory(csv)
add_subdirectory(json)
add_subdirectory(plot)

add_library(mimic_core INTERFACE)
target_link_libraries(mimic_core INTERFACE mimic_core_geometry mimic_core_values mimic_core_csv
  mimic_core_json mimic_core_plot mimic_core_obstacles)
