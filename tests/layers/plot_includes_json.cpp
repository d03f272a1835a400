// Must not compile: core/plot uses the value types alone, no codec.
#include "core/json/json_codec.hpp"
