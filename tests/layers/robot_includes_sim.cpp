// Must not compile: the robot library (below the simulator, the server and the client) knows no simulator.
#include "sim/panda_sim.hpp"
