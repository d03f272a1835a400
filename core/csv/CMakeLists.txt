# core/csv: CSV cells, a demonstration and a trajectory as CSV.
add_library(mimic_core_csv csv.cpp demonstration_csv.cpp trajectory_writer.cpp)
mimic_export_headers(mimic_core_csv core/csv)
target_link_libraries(mimic_core_csv PUBLIC mimic_core_values)
mimic_warnings(mimic_core_csv)
