# Fuzz harnesses (one per reader a user's bytes reach); each defines LLVMFuzzerTestOneInput.
# With clang and MIMIC_FUZZ=ON (the asan-ubsan preset) they link libFuzzer and CTest runs each
# for a few seconds from its seed corpus (fuzz.<name>); with any other compiler they link
# replay_main.cpp and CTest replays the corpus once (fuzz.<name>.seeds), a regression test.
# Long runs: scripts/fuzz (docs/reliability.md).
set(MIMIC_FUZZ_SECONDS 7 CACHE STRING "Seconds each harness fuzzes in the test command")
set(MIMIC_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)            # seeds (make_seeds.py writes them)
set(MIMIC_FUZZ_REGRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/regressions)  # inputs that once failed, kept

function(mimic_fuzzer name)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE ${ARGN})
  mimic_export_headers(${name}_fuzzer tests/fuzz)
  mimic_warnings(${name}_fuzzer)
  set(extra_seeds)
  if(name STREQUAL "tflite")
    set(extra_seeds ${MIMIC_MODELS_DIR})  # the MediaPipe models, when set-up has fetched them
  endif()
  if(MIMIC_FUZZ)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    # New inputs go to a scratch folder (the first one named); the committed corpus is only read.
    add_test(NAME fuzz.${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}_fuzzer> ${MIMIC_FUZZ_SECONDS}
              ${MIMIC_FUZZ_CORPUS}/${name} ${MIMIC_FUZZ_REGRESSIONS}/${name} ${extra_seeds})
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 120)
  else()
    target_sources(${name}_fuzzer PRIVATE replay_main.cpp)
    add_test(NAME fuzz.${name}.seeds COMMAND ${name}_fuzzer ${MIMIC_FUZZ_CORPUS}/${name} ${MIMIC_FUZZ_REGRESSIONS}/${name})
  endif()
endfunction()

mimic_fuzzer(archive mimic_extract)
mimic_fuzzer(layout mimic_extract ${OpenCV_LIBS})
mimic_fuzzer(bag mimic_extract mimic_testbags)
mimic_fuzzer(trajectory mimic_features)
mimic_fuzzer(tflite mimic_tflite)
mimic_fuzzer(api mimic_server mimic_storage_sqlite)
target_include_directories(layout_fuzzer SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
