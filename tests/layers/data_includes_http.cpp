// Must not compile: the data folder and its caches know no HTTP (a missing frame is FrameNotFound).
#include "server/http/api.hpp"
