// Must not compile: the SkillStore interface (storage/skill_store.hpp) knows no SQL store.
#include "storage/sql/sql_store.hpp"
