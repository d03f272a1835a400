# client/commands: the mimic CLI's subcommands. commands.hpp declares them all; completion and the
# rollout's options (shared by rollout, execute and trajectory) live here, the commands in
# server/ (they call mimicd) and offline/ (they run here; execute may fetch its trajectory from a
# server over gRPC, so offline uses server, never the other way).
add_library(mimic_commands completion.cpp rollout_options.cpp)
mimic_export_headers(mimic_commands client/commands)
target_link_libraries(mimic_commands PUBLIC mimic_client_support mimic_http_client mimic_dmp mimic_plan CLI11::CLI11)
mimic_warnings(mimic_commands)

add_subdirectory(server)
add_subdirectory(offline)
