// Must not compile: the server opens a store through storage/open_store.hpp; the dialects
// are mimic_storage's own (PRIVATE).
#include "storage/sqlite/sqlite_store.hpp"
