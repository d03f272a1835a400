find_package(benchmark REQUIRED)

# bench_dmp: the DMP targets of the foundation (fit, rollout, accuracy) on the smooth demo.
add_executable(bench_dmp dmp_bench.cpp ${MIMIC_ROOT}/tests/support/smooth_demo.cpp
  ${MIMIC_ROOT}/tests/support/generalization.cpp)
mimic_export_headers(bench_dmp tests/support)
target_link_libraries(bench_dmp PRIVATE mimic_features benchmark::benchmark)
mimic_warnings(bench_dmp)

# bench_promp: learning one skill from five demonstrations (learn/promp/), and a served spread and via-point.
add_executable(bench_promp promp_bench.cpp)
target_link_libraries(bench_promp PRIVATE mimic_promp mimic_synth benchmark::benchmark)
mimic_warnings(bench_promp)

# bench_plan: a trajectory within the Panda's limits (plan/, robot/), the server's hot path.
add_executable(bench_plan plan_bench.cpp)
target_link_libraries(bench_plan PRIVATE mimic_plan benchmark::benchmark)
target_compile_definitions(bench_plan PRIVATE MIMIC_EXAMPLE_CSV="${MIMIC_ROOT}/examples/pick-and-place.csv")
mimic_warnings(bench_plan)

# http_load: the loopback load generator used by bench/trajectory_load.sh.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_executable(http_load http_load.cpp)
target_link_libraries(http_load PRIVATE Boost::headers CLI11::CLI11 Threads::Threads)
mimic_warnings(http_load)

# bench_tflite: one inference of each MediaPipe Hands model (1 and 2 threads).
add_executable(bench_tflite tflite_bench.cpp)
target_link_libraries(bench_tflite PRIVATE mimic_tflite benchmark::benchmark)
target_compile_definitions(bench_tflite PRIVATE MIMIC_MODELS_DIR_DEFAULT="${MIMIC_MODELS_DIR}")
mimic_warnings(bench_tflite)

# bench_hands: MediaPipe Hands end to end on a 640x480 frame (static, palm only, tracking).
add_executable(bench_hands hands_bench.cpp)
target_link_libraries(bench_hands PRIVATE mimic_hands mimic_imageio benchmark::benchmark)
target_compile_definitions(bench_hands PRIVATE MIMIC_MODELS_DIR_DEFAULT="${MIMIC_MODELS_DIR}"
  MIMIC_TESTDATA_DIR_DEFAULT="${MIMIC_TESTDATA_DIR}")
mimic_warnings(bench_hands)

# bench_sim: the simulator (arm model, controller tick, a free-space step, the paper task against
# real time in its contact scene).
add_executable(bench_sim sim_bench.cpp)
target_link_libraries(bench_sim PRIVATE mimic_sim mimic_synth mimic_features benchmark::benchmark)
mimic_warnings(bench_sim)

# grpc_load: the gRPC face's load generator and pacing probe (bench/grpc_bench.sh).
add_executable(grpc_load grpc_load.cpp)
target_link_libraries(grpc_load PRIVATE mimic_grpc_proto CLI11::CLI11 Threads::Threads)
mimic_warnings(grpc_load)
