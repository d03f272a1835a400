# client: the mimic command line (its HTTP client is client/http).
add_subdirectory(http)

add_executable(mimic
  main.cpp
  cli_values.cpp
  files.cpp
  demo_overlay.cpp
  output.cpp
  limits_summary.cpp
  pack_folder.cpp
  commands/learn.cpp
  commands/learn_together.cpp
  commands/learn_params_arg.cpp
  commands/rollout.cpp
  commands/rollout_options.cpp
  commands/hands.cpp
  commands/track.cpp
  commands/synth.cpp
  commands/server_commands.cpp
  commands/server_calls.cpp
  commands/upload.cpp
  commands/demo_commands.cpp
  commands/library_commands.cpp
  commands/trajectory_commands.cpp
  commands/token_commands.cpp
  commands/ops_commands.cpp
  commands/completion.cpp
  commands/execute.cpp
  commands/grpc_trajectory.cpp
  commands/admin.cpp)
find_package(LibArchive REQUIRED)  # a folder of frames is uploaded as a tar
target_link_libraries(mimic PRIVATE mimic_features mimic_promp mimic_plan mimic_hands mimic_imageio mimic_extract mimic_synth mimic_sim mimic_http_client mimic_storage
                                    mimic_recording mimic_grpc_proto LibArchive::LibArchive CLI11::CLI11)
mimic_export_headers(mimic client)
mimic_warnings(mimic)
