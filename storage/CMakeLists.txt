# storage: the skill library behind the SkillStore interface: SQLite (the default, embedded) and
# PostgreSQL (many instances on one database).
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_library(mimic_storage
  sqlite.cpp
  migrations.cpp
  sqlite_store.cpp
  sqlite_store_library.cpp
  sqlite_store_tokens.cpp
  postgres.cpp
  postgres_migrations.cpp
  postgres_resolutions.cpp
  postgres_store_tokens.cpp
  postgres_store.cpp
  postgres_store_library.cpp
  open_store.cpp)
mimic_export_headers(mimic_storage storage)
target_link_libraries(mimic_storage PUBLIC SQLite::SQLite3 PkgConfig::LIBPQ)
mimic_warnings(mimic_storage)
