# server/http: HTTP's vocabulary below any route or transport: Request, Response, ApiError (the
# problem document), the request target and query values, content negotiation, caching
# validators, the request policy (framing, Host, Origin) and the routing table.
add_library(mimic_server_http
  caching.cpp
  negotiation.cpp
  query.cpp
  request_policy.cpp
  router.cpp)
mimic_export_headers(mimic_server_http server/http)
target_link_libraries(mimic_server_http PUBLIC mimic_core Boost::headers)
mimic_warnings(mimic_server_http)
