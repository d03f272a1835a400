// Must not compile: obstacle avoidance is below planning (plan/ uses it, not the reverse).
#include "plan/limited_rollout.hpp"
