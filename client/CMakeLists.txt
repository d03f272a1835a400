# client: the mimic command line, and its HTTP client as a library of its own (the examples
# call the server with it too).
find_package(Boost 1.74 REQUIRED)
add_library(mimic_http_client http_client.cpp)
target_include_directories(mimic_http_client PUBLIC ${MIMIC_ROOT})
target_link_libraries(mimic_http_client PUBLIC Boost::headers nlohmann_json::nlohmann_json)
mimic_warnings(mimic_http_client)

add_executable(mimic
  main.cpp
  cli_values.cpp
  files.cpp
  demo_overlay.cpp
  commands/learn.cpp
  commands/rollout.cpp
  commands/hands.cpp
  commands/track.cpp
  commands/synth.cpp
  commands/server_commands.cpp
  commands/execute.cpp)
target_link_libraries(mimic PRIVATE mimic_learn mimic_hands mimic_imageio mimic_extract mimic_synth mimic_sim mimic_http_client
                                    CLI11::CLI11)
mimic_warnings(mimic)
