# schema: the wire contract. The JSON Schemas and the OpenAPI document are read by the server's
# build (server/CMakeLists.txt); the protos are compiled here into mimic_grpc_proto, the gRPC
# messages and stubs the server's gRPC face, the mimic client and the benchmarks share.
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

add_library(mimic_grpc_proto ${GEN_SOURCES})
target_include_directories(mimic_grpc_proto SYSTEM PUBLIC ${GEN})
target_link_libraries(mimic_grpc_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
mimic_export_headers(mimic_grpc_proto schema)  # proto_values.hpp

