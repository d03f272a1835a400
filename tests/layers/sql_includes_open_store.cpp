// Must not compile: open_store, in storage/ beside the interface, is a target above the SQL store.
#include "storage/open_store.hpp"
