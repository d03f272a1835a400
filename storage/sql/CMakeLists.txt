# storage/sql: the one SqlStore (sql_store*.cpp) over the dialect seam (sql.hpp: statements,
# rows, transactions), its row readers and the schema's migrations.
add_library(mimic_storage_sql sql.cpp migrations.cpp sql_store.cpp sql_store_library.cpp sql_store_tokens.cpp
  sql_store_distributions.cpp)
mimic_export_headers(mimic_storage_sql storage/sql)
target_link_libraries(mimic_storage_sql PUBLIC mimic_storage_interface)
mimic_warnings(mimic_storage_sql)
