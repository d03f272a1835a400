// Must not compile: a route is independent of the transport that carries it.
#include "server/transport/http_server.hpp"
