find_package(benchmark REQUIRED)

# bench_dmp: the DMP targets of the foundation (fit, rollout, accuracy) on the smooth demo.
add_executable(bench_dmp dmp_bench.cpp ${MIMIC_ROOT}/tests/support/smooth_demo.cpp)
target_link_libraries(bench_dmp PRIVATE mimic_learn benchmark::benchmark)
mimic_warnings(bench_dmp)

# http_load: the loopback load generator used by bench/trajectory_load.sh.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_executable(http_load http_load.cpp)
target_link_libraries(http_load PRIVATE Boost::headers CLI11::CLI11 Threads::Threads)
mimic_warnings(http_load)
