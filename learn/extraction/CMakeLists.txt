# learn/extraction: a recording -> a HandTrack with its quality report (hands per frame, the 3D
# hand, plausibility, grasp, the filter).
add_library(mimic_extract extraction.cpp)
mimic_export_headers(mimic_extract learn/extraction)
target_link_libraries(mimic_extract PUBLIC mimic_features mimic_hands mimic_recording)
mimic_warnings(mimic_extract)
