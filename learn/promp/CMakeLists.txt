# learn/promp: several demonstrations, one skill: time alignment, a distribution over the scaled
# DMP's parameters (a ProMP), its spread, via-points, outliers, grasp timing (docs/promp.md).
add_library(mimic_promp
  dtw.cpp
  time_alignment.cpp
  response_table.cpp
  weight_distribution.cpp
  grasp_timing.cpp
  outliers.cpp
  promp.cpp
  served_spread.cpp
  via_points.cpp
  promp_json.cpp
  aligned_set_json.cpp)
mimic_export_headers(mimic_promp learn/promp)
target_link_libraries(mimic_promp PUBLIC mimic_dmp)
mimic_warnings(mimic_promp)
