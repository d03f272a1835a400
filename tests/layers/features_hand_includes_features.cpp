// Must not compile: learn/features itself (learn_from) is above its sub-folders.
#include "learn/features/learn_from.hpp"
