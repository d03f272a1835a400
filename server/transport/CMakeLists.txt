# server/transport: the HTTP/1.1 transport (Boost.Beast): sessions, streamed uploads, timeouts,
# the connection cap. It hands every request to the App and knows no route.
add_library(mimic_server_transport http_server.cpp)
mimic_export_headers(mimic_server_transport server/transport)
target_link_libraries(mimic_server_transport PUBLIC mimic_server_app Boost::headers Threads::Threads)
mimic_warnings(mimic_server_transport)
