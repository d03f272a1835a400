# client/http: the CLI's HTTP client as a library of its own (example 05 calls the server with it).
# libcurl (Debian's libcurl4-openssl-dev) rather than a client of our own: https, IPv6, proxies
# and progress come with it (docs/libraries.md).
find_package(CURL REQUIRED)
add_library(mimic_http_client http_client.cpp)
mimic_export_headers(mimic_http_client client/http)
target_link_libraries(mimic_http_client PUBLIC nlohmann_json::nlohmann_json PRIVATE CURL::libcurl)
mimic_warnings(mimic_http_client)
