// Must not compile: the dialects are siblings; neither sees the other.
#include "storage/postgres/postgres_store.hpp"
