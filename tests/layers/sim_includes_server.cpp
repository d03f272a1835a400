// Must not compile: sim knows no server.
#include "server/app.hpp"
