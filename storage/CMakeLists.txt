# storage: the skill library behind the SkillStore interface: one SQL store (sql_store*.cpp) over
# SQLite (the default, embedded) and PostgreSQL (many instances on one database), each a dialect.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_library(mimic_storage
  sql.cpp
  migrations.cpp
  sql_store.cpp
  sql_store_library.cpp
  sql_store_tokens.cpp
  sql_store_distributions.cpp
  sqlite.cpp
  sqlite_store.cpp
  postgres.cpp
  postgres_resolutions.cpp
  postgres_store.cpp
  open_store.cpp)
mimic_export_headers(mimic_storage storage)
target_link_libraries(mimic_storage PUBLIC SQLite::SQLite3 PkgConfig::LIBPQ)
mimic_warnings(mimic_storage)
