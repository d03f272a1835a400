// Must not compile: the App owns the routing table but knows no route (server/routes/ fills it).
#include "server/routes/routes.hpp"
