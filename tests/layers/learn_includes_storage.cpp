// Must not compile: learn knows no database.
#include "storage/skill_store.hpp"
