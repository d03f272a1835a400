# server/routes: the API's routes, one file per resource, registered on an App by add_routes();
# the JSON views of stored rows, a trajectory request (shared with the gRPC face), and the files
# compiled in: the OpenAPI document and the web face (server/web/).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The OpenAPI description, bundled with the JSON Schemas at build time and compiled in.
file(GLOB MIMIC_SCHEMAS ${MIMIC_ROOT}/schema/*.schema.json)
set(OPENAPI_CPP ${CMAKE_CURRENT_BINARY_DIR}/openapi_json.cpp)
add_custom_command(OUTPUT ${OPENAPI_CPP}
  COMMAND /usr/bin/python3 ${MIMIC_ROOT}/scripts/yaml_to_cpp.py ${MIMIC_ROOT}/schema/openapi.yaml ${OPENAPI_CPP}
  DEPENDS ${MIMIC_ROOT}/schema/openapi.yaml ${MIMIC_ROOT}/scripts/yaml_to_cpp.py ${MIMIC_SCHEMAS}
  COMMENT "Embedding schema/openapi.yaml")

# The web face (server/web/), compiled in: every file of the folder, a new one included.
file(GLOB MIMIC_WEB_FILES CONFIGURE_DEPENDS ${MIMIC_ROOT}/server/web/*)
set(WEB_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${WEB_ASSETS_CPP}
  COMMAND /usr/bin/python3 ${MIMIC_ROOT}/scripts/embed_web.py ${WEB_ASSETS_CPP} ${MIMIC_WEB_FILES}
  DEPENDS ${MIMIC_WEB_FILES} ${MIMIC_ROOT}/scripts/embed_web.py
  COMMENT "Embedding the web face (server/web/)")

add_library(mimic_server_routes
  routes.cpp
  demos.cpp
  library.cpp
  ops.cpp
  tokens.cpp
  trajectory.cpp
  versions_from_demos.cpp
  aligned_demos.cpp
  imported_report.cpp
  served_distribution.cpp
  web.cpp
  views.cpp
  ${OPENAPI_CPP}
  ${WEB_ASSETS_CPP})
mimic_export_headers(mimic_server_routes server/routes)
target_link_libraries(mimic_server_routes PUBLIC mimic_server_app mimic_plan mimic_dmp mimic_promp PRIVATE mimic_features mimic_recording)
mimic_warnings(mimic_server_routes)
