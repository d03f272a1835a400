# client/commands/server: the commands that call mimicd (version, upload, demos, jobs, libraries,
# skills, trajectories, tokens, status, metrics), over HTTP and, for trajectories, gRPC.
add_library(mimic_commands_server
  server_commands.cpp
  server_calls.cpp
  upload.cpp
  demo_commands.cpp
  library_commands.cpp
  trajectory_commands.cpp
  token_commands.cpp
  ops_commands.cpp
  grpc_trajectory.cpp
  learn_params_arg.cpp)
mimic_export_headers(mimic_commands_server client/commands/server)
target_link_libraries(mimic_commands_server PUBLIC mimic_commands PRIVATE mimic_recording mimic_grpc_proto)
mimic_warnings(mimic_commands_server)
