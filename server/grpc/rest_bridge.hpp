#pragma once
// A gRPC call as the HTTP request it stands for, and the HTTP reply as the gRPC answer: the bridge
// that puts the gRPC face on the same App core (routes, auth, validation, errors) as the HTTP
// face, so no rule is written twice (docs/grpc.md).
//   request: the message's fields named in the path template fill it ({lib}, {id}, ...); the
//     others become the query (or the caller gives a JSON body); the `authorization` metadata
//     becomes the Authorization header.
//   reply: 2xx JSON into the response message (the JSON API's field names are the proto's);
//     a problem document into a gRPC status with the problem packed in its details.
#include <optional>
#include <string_view>

#include <google/protobuf/message.h>
#include <grpcpp/grpcpp.h>

#include "server/http/api.hpp"

namespace mimic::server {

// The HTTP status's gRPC code (docs/grpc.md#errors).
grpc::StatusCode grpc_code(http::status status);
// A gRPC status for a problem: the code, the detail, and the problem (mimic.v1.Problem: code,
// message, field, HTTP status) in a google.rpc.Status in the details.
grpc::Status grpc_status(http::status status, const std::string& code, const std::string& message, const std::string& field);
// The status of an HTTP reply: OK for 2xx, else its problem document.
grpc::Status grpc_status(const Response& reply);

// The request a call stands for, or (when a path field is missing) the status to answer.
struct Bridged {
  Request request;
  std::optional<grpc::Status> refused;
};
Bridged rest_request(const grpc::ServerContext& context, http::verb method, std::string_view path_template,
                     const google::protobuf::Message& message, const std::optional<Json>& body = std::nullopt);

// The reply into `out` (null: none wanted, as for an Empty response).
grpc::Status answer(const Response& reply, google::protobuf::Message* out);

}  // namespace mimic::server
