# learn/synth: synthesized RGB-D demonstrations with exact ground truth (mimic synth).
find_package(Threads REQUIRED)
find_package(LibArchive REQUIRED)
add_library(mimic_synth articulated_hand.cpp renderer.cpp scripts.cpp synth_writer.cpp varied_task.cpp)
mimic_export_headers(mimic_synth learn/synth)
target_link_libraries(mimic_synth PUBLIC mimic_core PRIVATE Threads::Threads LibArchive::LibArchive ${OpenCV_LIBS})
target_include_directories(mimic_synth SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The sphere tracer is the test suite's hottest loop: optimized in every build (the sanitizer
# preset compiles the rest at -O1 to keep its build short).
target_compile_options(mimic_synth PRIVATE -O2)
mimic_warnings(mimic_synth)
