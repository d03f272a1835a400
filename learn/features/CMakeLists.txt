# learn/features: from a hand's landmarks and depth to a learnable demonstration and from there to
# a skill. One library per folder, each exporting only its own headers (cmake/exports.cmake); each
# uses only those listed before it (docs/conventions.md#layers):
#   hand (one frame's hand: depth lookup, the 3D fit, the palm, orientation and grasp features)
#   track (a track over time: plausibility, gaps, the mean filter, jitter, the paper's Fig. 4)
#   hand, track  <-  learn/features itself (the grasp schedule, demonstration_from, learn_from)
add_subdirectory(hand)
add_subdirectory(track)

add_library(mimic_features
  grasp_schedule.cpp
  demonstration_from.cpp
  learn_from.cpp
  prepared_demonstration.cpp)
mimic_export_headers(mimic_features learn/features)
target_link_libraries(mimic_features PUBLIC mimic_features_hand mimic_features_track mimic_core mimic_dmp)
mimic_warnings(mimic_features)
