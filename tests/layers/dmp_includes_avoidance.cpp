// Must not compile: the DMP knows its coupling seam, not the obstacle avoidance behind it.
#include "learn/avoidance/obstacle_coupling.hpp"
