# server/grpc: the gRPC face of mimicd (schema/proto/mimic/v1/skill_library.proto) over the same
# App core as the HTTP face; gRPC and protobuf from Debian (docs/libraries.md). The generated
# messages and stubs are schema/'s (mimic_grpc_proto).
find_package(gRPC CONFIG REQUIRED)
add_library(mimic_grpc
  grpc_face.cpp
  rest_bridge.cpp
  skill_library_service.cpp)
mimic_export_headers(mimic_grpc server/grpc)
target_link_libraries(mimic_grpc PUBLIC mimic_server_app mimic_server_routes mimic_grpc_proto PRIVATE gRPC::grpc++_reflection)
mimic_warnings(mimic_grpc)
