# storage/sqlite: the SQLite dialect (the default, embedded in the data folder).
add_library(mimic_storage_sqlite sqlite.cpp sqlite_store.cpp)
mimic_export_headers(mimic_storage_sqlite storage/sqlite)
target_link_libraries(mimic_storage_sqlite PUBLIC mimic_storage_sql SQLite::SQLite3)
mimic_warnings(mimic_storage_sqlite)
