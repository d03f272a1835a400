find_package(benchmark REQUIRED)

# bench_dmp: the DMP targets of the foundation (fit, rollout, accuracy) on the smooth demo.
add_executable(bench_dmp dmp_bench.cpp ${MIMIC_ROOT}/tests/support/smooth_demo.cpp)
target_link_libraries(bench_dmp PRIVATE mimic_learn benchmark::benchmark)
mimic_warnings(bench_dmp)
