# client: the mimic command line (its HTTP client is client/http, its commands client/commands).
# One library per folder, each exporting only its own headers (cmake/exports.cmake):
#   http (the HTTP client)   client/ itself (values, files, output, overlays, packing a folder)
#   http, client  <-  commands (commands.hpp, completion, the rollout's options)
#   commands  <-  commands/server (the commands that call mimicd)  <-  commands/offline (the
#   commands that run here: learn, rollout, hands, track, synth, execute, admin)
# main.cpp composes them into mimic.
add_subdirectory(http)

find_package(LibArchive REQUIRED)  # a folder of frames is uploaded as a tar
add_library(mimic_client_support
  cli_values.cpp
  files.cpp
  demo_overlay.cpp
  output.cpp
  limits_summary.cpp
  pack_folder.cpp)
mimic_export_headers(mimic_client_support client)
target_link_libraries(mimic_client_support PUBLIC mimic_core PRIVATE LibArchive::LibArchive)
mimic_warnings(mimic_client_support)

add_subdirectory(commands)

add_executable(mimic main.cpp)
target_link_libraries(mimic PRIVATE mimic_commands mimic_commands_server mimic_commands_offline mimic_http_client
                                    mimic_client_support CLI11::CLI11)
mimic_warnings(mimic)
