#include "server/grpc/grpc_face.hpp"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include <chrono>
#include <stdexcept>

#include "server/grpc/skill_library_service.hpp"

namespace mimic::server {

struct GrpcFace::Impl {
  explicit Impl(App& app) : service(app) {}
  SkillLibraryService service;
  std::unique_ptr<grpc::Server> server;
};

GrpcFace::GrpcFace(App& app) : impl_(std::make_unique<Impl>(app)) {}

GrpcFace::~GrpcFace() { stop(0); }

int GrpcFace::start(const std::string& address, int port) {
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int bound = 0;
  // An IPv6 address goes in brackets, as in a URL.
  const std::string host = address.find(':') != std::string::npos ? "[" + address + "]" : address;
  builder.AddListeningPort(host + ":" + std::to_string(port), grpc::InsecureServerCredentials(), &bound);
  builder.RegisterService(&impl_->service);
  // Uploads come in chunks of up to 4 MiB (gRPC's default message limit); a whole trajectory of the
  // server's sample limit must fit in one reply.
  builder.SetMaxSendMessageSize(256 << 20);
  impl_->server = builder.BuildAndStart();
  if (!impl_->server || bound == 0) throw std::runtime_error("cannot listen for gRPC on " + host + ":" + std::to_string(port));
  // The whole server ("") and the service by name, as grpc.health.v1 clients ask.
  impl_->server->GetHealthCheckService()->SetServingStatus(true);
  impl_->server->GetHealthCheckService()->SetServingStatus(v1::SkillLibrary::service_full_name(), true);
  return bound;
}

void GrpcFace::stop(double grace_seconds) {
  if (!impl_->server) return;
  impl_->server->GetHealthCheckService()->SetServingStatus(false);  // every name: NOT_SERVING
  impl_->service.stop();
  impl_->server->Shutdown(std::chrono::system_clock::now() +
                          std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(grace_seconds)));
  impl_->server->Wait();
  impl_->server.reset();
}

}  // namespace mimic::server
