// Must not compile: the one SQL store is below its dialects (storage/CMakeLists.txt).
#include "storage/sqlite/sqlite_store.hpp"
