# learn/features: from a hand's landmarks and depth to a learnable demonstration (the 3D hand,
# orientation and grasp features, plausibility, gaps, the mean filter) and from there to a skill
# (learn_from), plus the paper's Fig. 4 of a track.
add_library(mimic_features
  depth_lookup.cpp
  hand_features.cpp
  hand_fit.cpp
  palm_fit.cpp
  palm_side.cpp
  grasp_schedule.cpp
  track_plausibility.cpp
  gap_filling.cpp
  mean_filter.cpp
  demonstration_from.cpp
  learn_from.cpp
  prepared_demonstration.cpp
  track_jitter.cpp
  track_plot.cpp)
mimic_export_headers(mimic_features learn/features)
target_link_libraries(mimic_features PUBLIC mimic_core mimic_dmp)
mimic_warnings(mimic_features)
