// Must not compile: learn/features/track and learn/features/hand are siblings.
#include "learn/features/hand/hand_features.hpp"
