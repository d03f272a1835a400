// Must not compile: HTTP's vocabulary (requests, replies, the routing table) knows no App.
#include "server/app/app.hpp"
