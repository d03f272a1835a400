#include "server/grpc/rest_bridge.hpp"

#include <google/protobuf/util/json_util.h>

#include "mimic/v1/skill_library.pb.h"

namespace mimic::server {

grpc::StatusCode grpc_code(http::status status) {
  switch (static_cast<int>(status)) {
    case 400: case 406: case 411: case 415: case 422: return grpc::StatusCode::INVALID_ARGUMENT;
    case 401: return grpc::StatusCode::UNAUTHENTICATED;
    case 403: return grpc::StatusCode::PERMISSION_DENIED;
    case 404: return grpc::StatusCode::NOT_FOUND;
    case 405: return grpc::StatusCode::UNIMPLEMENTED;
    case 408: return grpc::StatusCode::DEADLINE_EXCEEDED;
    case 409: return grpc::StatusCode::FAILED_PRECONDITION;
    case 413: case 429: case 431: case 507: return grpc::StatusCode::RESOURCE_EXHAUSTED;
    case 503: return grpc::StatusCode::UNAVAILABLE;
    default: return static_cast<int>(status) < 400 ? grpc::StatusCode::OK : grpc::StatusCode::INTERNAL;
  }
}

grpc::Status grpc_status(http::status status, const std::string& code, const std::string& message, const std::string& field) {
  v1::Problem problem;
  problem.set_code(code);
  problem.set_message(message);
  problem.set_field(field);
  problem.set_http_status(static_cast<int>(status));
  v1::RpcStatus details;
  const grpc::StatusCode c = grpc_code(status);
  details.set_code(static_cast<int>(c));
  details.set_message(message);
  details.add_details()->PackFrom(problem);
  return grpc::Status(c, message, details.SerializeAsString());
}

grpc::Status grpc_status(const Response& reply) {
  const int s = static_cast<int>(reply.status);
  if (s < 400) return grpc::Status::OK;
  std::string code = "http_" + std::to_string(s), message = std::string(http::obsolete_reason(reply.status)), field;
  try {
    const Json p = Json::parse(reply.body);
    code = p.value("code", code);
    message = p.value("detail", message);
    if (p.contains("field") && p["field"].is_string()) field = p["field"];
  } catch (const Json::exception&) {  // not a problem document: the status alone
  }
  return grpc_status(reply.status, code, message, field);
}

namespace {

std::string text_of(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

Bridged rest_request(const grpc::ServerContext& context, http::verb method, std::string_view path_template,
                     const google::protobuf::Message& message, const std::optional<Json>& body) {
  Bridged out;
  Request& r = out.request;
  r.method = method;
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;  // the HTTP API's names
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  Json fields = Json::parse(json);
  // The path: each {name} from the field of that name.
  std::string path;
  for (std::size_t i = 0; i < path_template.size();) {
    if (path_template[i] != '{') {
      path += path_template[i++];
      continue;
    }
    const std::size_t end = path_template.find('}', i);
    const std::string name(path_template.substr(i + 1, end - i - 1));
    if (!fields.contains(name) || text_of(fields[name]).empty()) {
      out.refused = grpc_status(http::status::bad_request, "missing_field", name + " is required", name);
      return out;
    }
    path += text_of(fields[name]);
    fields.erase(name);
    i = end + 1;
  }
  r.path = path;
  if (body) {
    r.body = dump_json(*body);
    r.headers.set(http::field::content_type, "application/json");
  } else {
    for (const auto& [key, value] : fields.items()) r.query[key] = text_of(value);
  }
  const auto& metadata = context.client_metadata();
  if (const auto auth = metadata.find("authorization"); auth != metadata.end())
    r.headers.set(http::field::authorization, std::string(auth->second.data(), auth->second.size()));
  return out;
}

grpc::Status answer(const Response& reply, google::protobuf::Message* out) {
  if (grpc::Status s = grpc_status(reply); !s.ok()) return s;
  if (!out || reply.body.empty()) return grpc::Status::OK;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = true;  // the JSON API may say more than the message holds
  const auto parsed = google::protobuf::util::JsonStringToMessage(reply.body, out, options);
  if (!parsed.ok()) return grpc::Status(grpc::StatusCode::INTERNAL, "cannot translate the reply: " + std::string(parsed.message()));
  return grpc::Status::OK;
}

}  // namespace mimic::server
