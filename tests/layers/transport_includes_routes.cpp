// Must not compile: the transport hands requests to the App and knows no route.
#include "server/routes/routes.hpp"
