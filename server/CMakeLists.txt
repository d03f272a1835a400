# server: mimicd, the HTTP API (and the gRPC face) over the skill library. One library per folder,
# each exporting only its own headers (cmake/exports.cmake); each uses only those listed before it
# (docs/conventions.md#layers):
#   http (requests, replies, errors, query values, negotiation, caching, the routing table)
#   metrics (counters and histograms, the process's figures)
#   data (the data folder, a recording's frames, caches)  <-  jobs (the queue, the runner, workers)
#   http, metrics, data, jobs  <-  app (App: auth, admission, errors; the upload rules)
#   app  <-  routes (one file per resource, the web face's files, the OpenAPI document)
#   app  <-  transport (Boost.Beast)      app, routes  <-  grpc (the gRPC face)
# mimicd's main.cpp composes them: the App, its routes, the transport and the gRPC face.
find_package(Boost 1.74 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(http)
add_subdirectory(metrics)
add_subdirectory(data)
add_subdirectory(jobs)
add_subdirectory(app)
add_subdirectory(routes)
add_subdirectory(transport)
add_subdirectory(grpc)

# Every server library, for the tests and harnesses that drive the whole server below the socket.
add_library(mimic_server INTERFACE)
target_link_libraries(mimic_server INTERFACE mimic_server_http mimic_server_metrics mimic_server_data
  mimic_server_jobs mimic_server_app mimic_server_routes mimic_server_transport)

add_executable(mimicd main.cpp)
target_link_libraries(mimicd PRIVATE mimic_server_app mimic_server_routes mimic_server_transport mimic_grpc CLI11::CLI11)
mimic_warnings(mimicd)
