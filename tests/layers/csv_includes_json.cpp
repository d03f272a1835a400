// Must not compile: core/csv is below core/json (json reads a trajectory's CSV face from csv).
#include "core/json/json_codec.hpp"
