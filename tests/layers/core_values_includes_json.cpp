// Must not compile: the value types of core/ know no codec; core/json is above them.
#include "core/json/json_codec.hpp"
