// Must not compile: the distribution over DMPs knows no hand features (nor anything above: HTTP, storage).
#include "learn/features/learn_from.hpp"
