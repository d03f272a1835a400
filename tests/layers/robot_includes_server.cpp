// Must not compile: the robot library knows no server.
#include "server/app/app.hpp"
