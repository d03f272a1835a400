# client/http: the CLI's HTTP client as a library of its own (example 05 calls the server with it).
find_package(Boost 1.74 REQUIRED)
add_library(mimic_http_client http_client.cpp)
mimic_export_headers(mimic_http_client client/http)
target_link_libraries(mimic_http_client PUBLIC Boost::headers nlohmann_json::nlohmann_json)
mimic_warnings(mimic_http_client)
