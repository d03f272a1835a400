# core/geometry: the basic types (Vec3, Quat), rotations and Euler angles, the pinhole camera.
add_library(mimic_core_geometry rotation.cpp camera.cpp)
mimic_export_headers(mimic_core_geometry core/geometry)
target_link_libraries(mimic_core_geometry PUBLIC Eigen3::Eigen)
mimic_warnings(mimic_core_geometry)
