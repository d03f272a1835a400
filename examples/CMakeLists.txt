# examples/: small programs, each teaching one thing (docs/examples.md). Each is a CTest test run
# with real inputs whose output is checked, so an example that breaks fails the suite.
# mimic_example(NN_name libraries...): examples/NN_name.cpp -> build/<preset>/examples/NN_name.
function(mimic_example name)
  add_executable(example_${name} ${name}.cpp)
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(example_${name} PRIVATE ${ARGN})
  mimic_warnings(example_${name})
endfunction()

mimic_example(01_learn_and_rollout mimic_features)
mimic_example(02_find_hands mimic_hands mimic_imageio)
mimic_example(03_extract_track mimic_extract)
mimic_example(04_simulate mimic_features mimic_plan mimic_sim)

if(BUILD_TESTING)
  # PASS_REGULAR_EXPRESSION overrides the exit status, so each regex names the success line the
  # example prints only when it worked (and FAIL_REGULAR_EXPRESSION catches its failure words).
  add_test(NAME examples.01_learn_and_rollout
    COMMAND example_01_learn_and_rollout ${CMAKE_CURRENT_SOURCE_DIR}/pick-and-place.csv)
  set_tests_properties(examples.01_learn_and_rollout PROPERTIES
    PASS_REGULAR_EXPRESSION "learned from 121 samples: tau [0-9.]+ s.*rollout: [0-9]+ samples.*mm from the goal, reached"
    FAIL_REGULAR_EXPRESSION "NOT reached|terminate called")

  add_test(NAME examples.02_find_hands
    COMMAND example_02_find_hands ${MIMIC_MODELS_DIR} ${MIMIC_TESTDATA_DIR}/hands/victory.jpg)
  set_tests_properties(examples.02_find_hands PROPERTIES
    PASS_REGULAR_EXPRESSION "image: 1 hand\\(s\\).*hand \\(label (Left|Right), score [0-9.]+, presence [0-9.]+\\): wrist at pixel \\([0-9]+, [0-9]+\\)"
    FAIL_REGULAR_EXPRESSION "terminate called")

  add_test(NAME examples.03_extract_track
    COMMAND example_03_extract_track ${MIMIC_MODELS_DIR} ${MIMIC_TESTDATA_DIR}/real/hrt1-pick-place/task_1)
  set_tests_properties(examples.03_extract_track PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "open3d recording, 40 frames.*hand in [0-9]+/40 frames.*grasp \\(closure\\) closes [1-9].*hand turns between frames: median [0-4][.][0-9] deg raw.*track: 40 samples"
    FAIL_REGULAR_EXPRESSION "terminate called")

  add_test(NAME examples.04_simulate
    COMMAND example_04_simulate ${CMAKE_CURRENT_SOURCE_DIR}/pick-and-place.csv)
  set_tests_properties(examples.04_simulate PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "tracking: position rms [0-9.]+ mm.*task: success"
    FAIL_REGULAR_EXPRESSION "FAILED|terminate called")
endif()

mimic_example(05_call_the_server mimic_http_client)
if(BUILD_TESTING)
  add_test(NAME examples.05_call_the_server
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/with_server.sh $<TARGET_FILE:mimicd> $<TARGET_FILE:example_05_call_the_server>
      ${CMAKE_CURRENT_SOURCE_DIR}/pick-and-place.csv)
  set_tests_properties(examples.05_call_the_server PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "skill examples/pick-and-place v1 learned.*trajectory: [0-9]+ samples over [0-9.]+ s, ends at"
    FAIL_REGULAR_EXPRESSION "terminate called|did not start|HTTP [0-9]+")
endif()
