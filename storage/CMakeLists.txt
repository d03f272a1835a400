# storage: the SQLite skill library behind the SkillStore interface.
find_package(SQLite3 REQUIRED)
add_library(mimic_storage
  sqlite.cpp
  migrations.cpp
  sqlite_store.cpp
  sqlite_store_library.cpp)
mimic_export_headers(mimic_storage storage)
target_link_libraries(mimic_storage PUBLIC SQLite::SQLite3)
mimic_warnings(mimic_storage)
