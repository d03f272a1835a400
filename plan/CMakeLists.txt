# plan: trajectories a robot accepts. A skill's rollout (learn/dmp) within a robot's limits
# (robot/): time-scaled where it would break one, its feasibility as the replies show it, and its
# joint-space form. The server and the client both plan through it, so every face serves the same.
add_library(mimic_plan
  limited_rollout.cpp
  limits_json.cpp
  joint_trajectory.cpp
  obstacle_plan.cpp
  obstacle_detour.cpp)
mimic_export_headers(mimic_plan plan)
target_link_libraries(mimic_plan PUBLIC mimic_dmp mimic_avoidance mimic_robot)
mimic_warnings(mimic_plan)
