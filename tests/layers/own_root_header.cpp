// Compiles: a folder with sub-targets exports its own headers (cmake/exports.cmake; the control case).
#include "core/hand_track.hpp"
