// Must not compile: the App is the pure handler below the transport.
#include "server/transport/http_server.hpp"
