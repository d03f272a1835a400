# core/json: the JSON codecs of the value types (json_codec.hpp), the reader that names a bad
# field, JSON text (a trajectory's CSV face comes from core/csv).
add_library(mimic_core_json
  json_reader.cpp
  json_text.cpp
  json_params.cpp
  json_skill.cpp
  json_hand_track.cpp
  json_hands.cpp
  json_trajectory.cpp
  json_demonstration.cpp
  json_obstacle.cpp)
mimic_export_headers(mimic_core_json core/json)
target_link_libraries(mimic_core_json PUBLIC mimic_core_values mimic_core_csv mimic_core_obstacles nlohmann_json::nlohmann_json)
mimic_warnings(mimic_core_json)
