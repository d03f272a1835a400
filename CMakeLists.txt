cmake_minimum_required(VERSION 3.25)
project(mimic VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIMIC_WERROR "Treat warnings as errors (on in CI)" OFF)
option(MIMIC_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)

# ccache, where installed: a rebuild of unchanged sources costs a cache look-up. The source folder
# is the base directory, so clones and worktrees of the repository share one cache.
option(MIMIC_CCACHE "Compile through ccache when it is installed" ON)
find_program(MIMIC_CCACHE_PROGRAM ccache)
if(MIMIC_CCACHE AND MIMIC_CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
      ${MIMIC_CCACHE_PROGRAM})
endif()

include(cmake/warnings.cmake)
include(cmake/exports.cmake)
# No code here reads errno after a math call; without the errno check sqrt() is one instruction.
add_compile_options(-fno-math-errno)
# The build machine's vector units (AVX2/AVX-512 for the model runner's GEMMs). For every target
# alike: Eigen's alignment must agree across translation units.
option(MIMIC_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
if(MIMIC_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# The MediaPipe Hands models (scripts/fetch_models puts them here); mimicd and mimic default to it.
set(MIMIC_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models" CACHE PATH "Default models folder")
# The shared test data (hand images and references), read in place by tests and benchmarks:
# ../shared/testdata beside the repository, or $MIMIC_TESTDATA_DIR (a clone elsewhere).
if(DEFINED ENV{MIMIC_TESTDATA_DIR})
  set(MIMIC_TESTDATA_DEFAULT "$ENV{MIMIC_TESTDATA_DIR}")
else()
  set(MIMIC_TESTDATA_DEFAULT "${CMAKE_CURRENT_SOURCE_DIR}/../shared/testdata")
  # A local clone (git clone . elsewhere) finds it beside the repository it was cloned from.
  if(NOT EXISTS "${MIMIC_TESTDATA_DEFAULT}")
    execute_process(COMMAND git -C "${CMAKE_CURRENT_SOURCE_DIR}" config --get remote.origin.url
                    OUTPUT_VARIABLE MIMIC_ORIGIN OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(MIMIC_ORIGIN AND EXISTS "${MIMIC_ORIGIN}/../shared/testdata")
      get_filename_component(MIMIC_TESTDATA_DEFAULT "${MIMIC_ORIGIN}/../shared/testdata" ABSOLUTE)
    endif()
  endif()
endif()
set(MIMIC_TESTDATA_DIR "${MIMIC_TESTDATA_DEFAULT}" CACHE PATH "Shared test data")
if(NOT EXISTS "${MIMIC_TESTDATA_DIR}/hands/golden.json")
  message(WARNING "No shared test data at ${MIMIC_TESTDATA_DIR}: the hands and recording tests will fail. "
                  "Set MIMIC_TESTDATA_DIR to the shared testdata folder.")
endif()

# Fuzzing (tests/fuzz): with clang, the libraries that read a user's bytes get libFuzzer's coverage
# instrumentation and the harnesses link libFuzzer. Not the model runner's kernels: they are hot
# in every other test, and the fuzzer checks the loader, not the arithmetic.
option(MIMIC_FUZZ "Build the fuzz harnesses with libFuzzer (clang only)" OFF)
if(MIMIC_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MIMIC_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
endif()

# Every include names a path from the repository root (#include "core/geometry/rotation.hpp"), resolved
# only in targets that link the library exporting that folder (cmake/exports.cmake).
set(MIMIC_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(learn)
add_subdirectory(storage)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(plan)
add_subdirectory(schema)
add_subdirectory(server)
add_subdirectory(client)

if(MIMIC_FUZZ)
  foreach(lib mimic_core_geometry mimic_core_values mimic_core_csv mimic_core_json mimic_core_plot mimic_dmp
              mimic_features_hand mimic_features_track mimic_features mimic_recording mimic_extract mimic_storage_sql
              mimic_storage_sqlite mimic_storage_postgres mimic_storage mimic_server_http
              mimic_server_metrics mimic_server_data mimic_server_jobs mimic_server_app mimic_server_routes mimic_server_transport)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  set_source_files_properties(learn/tflite/model_file.cpp learn/tflite/model.cpp learn/tflite/memory_plan.cpp DIRECTORY learn/tflite
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(MIMIC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(examples)
