# learn/features/hand: one frame's hand from landmarks and depth: the depth lookup, the 3D hand
# fit, the palm plane and side, the orientation and grasp features.
add_library(mimic_features_hand depth_lookup.cpp hand_fit.cpp palm_fit.cpp palm_side.cpp hand_features.cpp)
mimic_export_headers(mimic_features_hand learn/features/hand)
target_link_libraries(mimic_features_hand PUBLIC mimic_core)
mimic_warnings(mimic_features_hand)
