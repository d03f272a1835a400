# core/plot: SVG line plots and the plots of a pose over time.
add_library(mimic_core_plot svg_plot.cpp pose_plot.cpp)
mimic_export_headers(mimic_core_plot core/plot)
target_link_libraries(mimic_core_plot PUBLIC mimic_core_values)
mimic_warnings(mimic_core_plot)
