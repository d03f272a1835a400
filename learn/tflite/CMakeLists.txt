# learn/tflite: the model runner. Optimized even in Debug builds of the rest (an unoptimized
# convolution is 50x slower).
add_library(mimic_tflite
  model_file.cpp
  model.cpp
  session.cpp
  memory_plan.cpp
  thread_pool.cpp
  gemm.cpp
  kernels_conv.cpp
  kernels_basic.cpp)
mimic_export_headers(mimic_tflite learn/tflite)
target_link_libraries(mimic_tflite PUBLIC Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(mimic_tflite PRIVATE Threads::Threads)
target_compile_options(mimic_tflite PRIVATE -O3 -ffp-contract=fast)
mimic_warnings(mimic_tflite)
