# server/metrics: request and job counters and latency histograms, and the process's own figures,
# in Prometheus' text format (GET /metrics).
add_library(mimic_server_metrics metrics.cpp process_metrics.cpp)
mimic_export_headers(mimic_server_metrics server/metrics)
target_link_libraries(mimic_server_metrics PUBLIC Threads::Threads)
mimic_warnings(mimic_server_metrics)
