#pragma once
// mimicd's gRPC server: mimic.v1.SkillLibrary (skill_library_service.hpp), the standard health
// service (grpc.health.v1.Health, SERVING while the App serves) and server reflection, on a port
// of its own (mimicd --grpc-port; off by default). docs/grpc.md.
#include <memory>
#include <string>

#include "server/app/app.hpp"

namespace mimic::server {

class GrpcFace {
 public:
  explicit GrpcFace(App& app);
  ~GrpcFace();
  // Listens on address:port (0: a free port) and returns the port. Throws when it cannot.
  int start(const std::string& address, int port);
  // Says NOT_SERVING, ends the streams and the calls (waiting up to `grace_seconds`).
  void stop(double grace_seconds = 5);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mimic::server
