# storage: the skill library behind the SkillStore interface: one SQL store (sql/) over SQLite
# (sqlite/: the default, embedded) and PostgreSQL (postgres/: many instances on one database), each
# a dialect. One library per folder, each exporting only its own headers (cmake/exports.cmake);
# each uses only those listed before it (docs/conventions.md#layers):
#   the interface (skill_store.hpp, records.hpp)  <-  sql (the store, its seam, migrations)
#   sql  <-  sqlite, postgres (the dialects: connections, statements)
#   sqlite, postgres  <-  open_store (a store from a --database value; mimic_storage)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)

add_library(mimic_storage_interface INTERFACE)
mimic_export_headers(mimic_storage_interface storage FILES skill_store.hpp records.hpp)

add_subdirectory(sql)
add_subdirectory(sqlite)
add_subdirectory(postgres)

add_library(mimic_storage open_store.cpp)
mimic_export_headers(mimic_storage storage FILES open_store.hpp)
target_link_libraries(mimic_storage PUBLIC mimic_storage_interface PRIVATE mimic_storage_sqlite mimic_storage_postgres)
mimic_warnings(mimic_storage)
