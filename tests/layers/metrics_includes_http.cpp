// Must not compile: the metrics count what they are told and know no HTTP types.
#include "server/http/api.hpp"
