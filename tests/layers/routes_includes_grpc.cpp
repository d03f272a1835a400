// Must not compile: the routes are below the gRPC face, which calls them.
#include "server/grpc/grpc_face.hpp"
