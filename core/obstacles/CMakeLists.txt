# core/obstacles: the obstacles a request names (spheres, boxes, vertical cylinders), their signed
# distances and extents, and a gripper as boxes for its clearance (docs/obstacles.md).
add_library(mimic_core_obstacles obstacle.cpp obstacle_distance.cpp obstacle_extent.cpp gripper_shape.cpp)
mimic_export_headers(mimic_core_obstacles core/obstacles)
target_link_libraries(mimic_core_obstacles PUBLIC mimic_core_values)
mimic_warnings(mimic_core_obstacles)
