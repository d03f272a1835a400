// Must not compile: learn/features/hand and learn/features/track are siblings.
#include "learn/features/track/gap_filling.hpp"
