# learn/dmp: Dynamic Movement Primitives: fitting a Skill to a Demonstration, rolling it out.
add_library(mimic_dmp
  basis.cpp
  finite_difference.cpp
  fit.cpp
  skill_model.cpp
  step_map.cpp
  spatial_scaling.cpp
  plateau.cpp
  grip_approach.cpp
  euler_angles.cpp
  orientation_spline.cpp
  rollout.cpp
  learn_skill.cpp)
mimic_export_headers(mimic_dmp learn/dmp)
target_link_libraries(mimic_dmp PUBLIC mimic_core)
mimic_warnings(mimic_dmp)
