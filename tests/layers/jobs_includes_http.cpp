// Must not compile: jobs know no HTTP (their errors are JSON of their own, error_json).
#include "server/http/api.hpp"
