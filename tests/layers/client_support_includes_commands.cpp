// Must not compile: client/'s helpers are below client/commands (client/CMakeLists.txt).
#include "client/commands/commands.hpp"
