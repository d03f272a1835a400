// Must not compile: sim knows no server.
#include "server/app/app.hpp"
