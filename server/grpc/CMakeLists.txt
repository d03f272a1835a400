# server/grpc: the gRPC face of mimicd (schema/proto/mimic/v1/skill_library.proto) over the same
# App core as the HTTP face; gRPC and protobuf from Debian (docs/libraries.md).
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)

set(MIMIC_PROTO_DIR ${MIMIC_ROOT}/schema/proto)
set(MIMIC_PROTO ${MIMIC_PROTO_DIR}/mimic/v1/skill_library.proto)
set(GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${GEN})
set(GEN_SOURCES ${GEN}/mimic/v1/skill_library.pb.cc ${GEN}/mimic/v1/skill_library.grpc.pb.cc)
set(GEN_HEADERS ${GEN}/mimic/v1/skill_library.pb.h ${GEN}/mimic/v1/skill_library.grpc.pb.h)
add_custom_command(OUTPUT ${GEN_SOURCES} ${GEN_HEADERS}
  COMMAND protobuf::protoc --proto_path=${MIMIC_PROTO_DIR} --cpp_out=${GEN} --grpc_out=${GEN}
    --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin> ${MIMIC_PROTO}
  DEPENDS ${MIMIC_PROTO}
  COMMENT "Generating the gRPC code of skill_library.proto")

# The generated messages and stubs: what the face, the client and the tests share.
add_library(mimic_grpc_proto ${GEN_SOURCES})
target_include_directories(mimic_grpc_proto SYSTEM PUBLIC ${GEN})
target_link_libraries(mimic_grpc_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)

add_library(mimic_grpc
  grpc_face.cpp
  rest_bridge.cpp
  skill_library_service.cpp)
mimic_export_headers(mimic_grpc server/grpc)
target_link_libraries(mimic_grpc PUBLIC mimic_server mimic_grpc_proto PRIVATE gRPC::grpc++_reflection)
mimic_warnings(mimic_grpc)
