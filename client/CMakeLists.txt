# client: the mimic command line (its HTTP client is client/http).
add_subdirectory(http)

add_executable(mimic
  main.cpp
  cli_values.cpp
  files.cpp
  demo_overlay.cpp
  commands/learn.cpp
  commands/rollout.cpp
  commands/rollout_options.cpp
  commands/hands.cpp
  commands/track.cpp
  commands/synth.cpp
  commands/server_commands.cpp
  commands/execute.cpp)
target_link_libraries(mimic PRIVATE mimic_features mimic_hands mimic_imageio mimic_extract mimic_synth mimic_sim mimic_http_client
                                    CLI11::CLI11)
mimic_export_headers(mimic client)
mimic_warnings(mimic)
