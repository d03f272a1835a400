// Must not compile: client/commands itself is below client/commands/server.
#include "client/commands/server/server_calls.hpp"
