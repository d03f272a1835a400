# storage/postgres: the PostgreSQL dialect (libpq: many mimicd instances on one database).
add_library(mimic_storage_postgres postgres.cpp postgres_resolutions.cpp postgres_store.cpp)
mimic_export_headers(mimic_storage_postgres storage/postgres)
target_link_libraries(mimic_storage_postgres PUBLIC mimic_storage_sql PkgConfig::LIBPQ)
mimic_warnings(mimic_storage_postgres)
