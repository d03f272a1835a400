# server/app: App, mimicd's API independent of the transport: auth and scopes, admission of
# uploads and jobs, the connection shares, every failure to its status; the rules an upload is
# held to by either face. Its routes are server/routes/'s, registered by add_routes().
add_library(mimic_server_app app.cpp auth.cpp upload_query.cpp upload_sink.cpp)
mimic_export_headers(mimic_server_app server/app)
target_link_libraries(mimic_server_app PUBLIC mimic_server_http mimic_server_data mimic_server_jobs
  mimic_server_metrics mimic_storage PRIVATE OpenSSL::Crypto)
target_compile_definitions(mimic_server_app PUBLIC MIMIC_MODELS_DIR_DEFAULT="${MIMIC_MODELS_DIR}")
mimic_warnings(mimic_server_app)
