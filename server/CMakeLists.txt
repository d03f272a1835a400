# server: mimicd, the HTTP API over the skill library.
find_package(Boost 1.74 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)

# The OpenAPI description, bundled with the JSON Schemas at build time and compiled in.
file(GLOB MIMIC_SCHEMAS ${MIMIC_ROOT}/schema/*.schema.json)
set(OPENAPI_CPP ${CMAKE_CURRENT_BINARY_DIR}/openapi_json.cpp)
add_custom_command(OUTPUT ${OPENAPI_CPP}
  COMMAND /usr/bin/python3 ${MIMIC_ROOT}/scripts/yaml_to_cpp.py ${MIMIC_ROOT}/schema/openapi.yaml ${OPENAPI_CPP}
  DEPENDS ${MIMIC_ROOT}/schema/openapi.yaml ${MIMIC_ROOT}/scripts/yaml_to_cpp.py ${MIMIC_SCHEMAS}
  COMMENT "Embedding schema/openapi.yaml")

# The web face (server/web/), compiled in.
file(GLOB MIMIC_WEB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(WEB_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${WEB_ASSETS_CPP}
  COMMAND /usr/bin/python3 ${MIMIC_ROOT}/scripts/embed_web.py ${WEB_ASSETS_CPP} ${MIMIC_WEB_FILES}
  DEPENDS ${MIMIC_WEB_FILES} ${MIMIC_ROOT}/scripts/embed_web.py
  COMMENT "Embedding the web face (server/web/)")

add_library(mimic_server
  app.cpp
  auth.cpp
  caching.cpp
  data_dir.cpp
  demo_frames.cpp
  http_server.cpp
  job_runner.cpp
  job_work.cpp
  job_worker.cpp
  jobs.cpp
  metrics.cpp
  process_metrics.cpp
  negotiation.cpp
  query.cpp
  request_policy.cpp
  router.cpp
  routes_demos.cpp
  routes_library.cpp
  routes_ops.cpp
  routes_tokens.cpp
  routes_trajectory.cpp
  routes_web.cpp
  upload_query.cpp
  upload_sink.cpp
  views.cpp
  ${OPENAPI_CPP}
  ${WEB_ASSETS_CPP})
mimic_export_headers(mimic_server server)
target_link_libraries(mimic_server PUBLIC mimic_features mimic_plan mimic_extract mimic_storage mimic_imageio Boost::headers OpenSSL::Crypto Threads::Threads)
mimic_warnings(mimic_server)

add_subdirectory(grpc)

add_executable(mimicd main.cpp)
target_link_libraries(mimicd PRIVATE mimic_server mimic_grpc CLI11::CLI11)
mimic_warnings(mimicd)
target_compile_definitions(mimic_server PUBLIC MIMIC_MODELS_DIR_DEFAULT="${MIMIC_MODELS_DIR}")
