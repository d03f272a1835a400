// Compiles: mimic_dmp's own header, from a target that links mimic_dmp (the control case).
#include "learn/dmp/rollout.hpp"
