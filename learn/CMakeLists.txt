# learn: from demonstrations to skills (camera models, hand features, filters, DMPs, readers).
add_library(mimic_learn
  camera.cpp
  depth_lookup.cpp
  hand_features.cpp
  gap_filling.cpp
  mean_filter.cpp
  finite_difference.cpp
  demonstration.cpp
  dmp/basis.cpp
  dmp/fit.cpp
  dmp/skill_model.cpp
  dmp/rollout.cpp
  dmp/learn_skill.cpp
  recording/trajectory_csv.cpp)
target_link_libraries(mimic_learn PUBLIC mimic_core)
mimic_warnings(mimic_learn)
