// Must not compile: the server serves trajectories within the robot's limits (robot/) but never
// links the simulator.
#include "sim/panda_sim.hpp"
