// Must not compile: core links nothing above it, so learn/ is not on its include path.
#include "learn/dmp/rollout.hpp"
