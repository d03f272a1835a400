// Must not compile: storage knows no HTTP.
#include "server/app/app.hpp"
