// Must not compile: core/geometry is below the value types (core/CMakeLists.txt).
#include "core/hand_track.hpp"
