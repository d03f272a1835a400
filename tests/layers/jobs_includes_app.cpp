// Must not compile: jobs know no App; the App admits and queues them.
#include "server/app/app.hpp"
