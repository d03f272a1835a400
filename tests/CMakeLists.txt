find_package(GTest REQUIRED)
include(GoogleTest)


add_library(mimic_testsupport support/smooth_demo.cpp support/npz.cpp)
mimic_export_headers(mimic_testsupport tests/support)
target_link_libraries(mimic_testsupport PUBLIC mimic_core)
target_compile_definitions(mimic_testsupport PUBLIC
  MIMIC_TESTDATA_DIR_DEFAULT="${MIMIC_TESTDATA_DIR}" MIMIC_MODELS_DIR_DEFAULT="${MIMIC_MODELS_DIR}")

# mimic_test(name LINKS libraries... SOURCES files...): one GoogleTest executable per module of
# tests/unit/ (the folder names the library under test), linking only what it tests, so a test
# that reaches past its module fails to build. Its tests are registered with CTest.
function(mimic_test name)
  cmake_parse_arguments(arg "" "" "LINKS;SOURCES;PROPERTIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINKS} mimic_testsupport GTest::gtest GTest::gtest_main)
  mimic_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${arg_PROPERTIES})
endfunction()

# (test_core links mimic_dmp for its fixtures: skills learned from the analytic demo.)
mimic_test(test_core LINKS mimic_core mimic_dmp SOURCES unit/core/rotation_test.cpp unit/core/camera_test.cpp unit/core/learn_params_test.cpp
  unit/core/json_codec_test.cpp unit/core/demonstration_csv_test.cpp unit/core/pose_plot_test.cpp
  unit/core/obstacle_test.cpp unit/core/obstacle_extent_test.cpp)
mimic_test(test_dmp LINKS mimic_dmp SOURCES unit/dmp/dmp_test.cpp unit/dmp/euler_dmp_test.cpp
  unit/dmp/spatial_scaling_test.cpp unit/dmp/finite_difference_test.cpp unit/dmp/unit_quat_log_test.cpp
  unit/dmp/orientation_follows_test.cpp unit/dmp/grip_approach_test.cpp
  support/generalization.cpp)
# Obstacle avoidance: the coupling term, the seam in the rollout, the clearance report, the detour.
mimic_test(test_avoidance LINKS mimic_avoidance SOURCES unit/avoidance/avoidance_test.cpp unit/avoidance/detour_test.cpp)
mimic_test(test_rollout_allocation LINKS mimic_dmp SOURCES unit/dmp/rollout_allocation_test.cpp)
mimic_test(test_promp LINKS mimic_promp mimic_synth SOURCES unit/promp/promp_test.cpp unit/promp/alignment_test.cpp
  unit/promp/conditioned_spread_test.cpp unit/promp/stored_distribution_test.cpp)
mimic_test(test_features LINKS mimic_features SOURCES unit/features/depth_lookup_test.cpp unit/features/hand_features_test.cpp unit/features/mean_filter_test.cpp
  unit/features/gap_filling_test.cpp unit/features/demonstration_test.cpp unit/features/grasp_schedule_test.cpp
  unit/features/hand_fit_test.cpp unit/features/track_plot_test.cpp unit/features/palm_fit_test.cpp
  unit/features/track_plausibility_test.cpp unit/features/palm_side_test.cpp)
mimic_test(test_tflite LINKS mimic_tflite mimic_hands SOURCES unit/tflite/tflite_ops_test.cpp
  unit/tflite/tflite_gemm_test.cpp unit/tflite/tflite_models_test.cpp)
add_library(mimic_testimages support/derived_images.cpp)
target_link_libraries(mimic_testimages PUBLIC mimic_testsupport mimic_imageio)
mimic_warnings(mimic_testimages)
# Counts every malloc by interposing glibc's; a sanitizer's allocator interposes it too, so
# this test is left to the unsanitized build.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  mimic_test(test_tflite_allocation LINKS mimic_hands mimic_imageio SOURCES unit/tflite/tflite_allocation_test.cpp)
endif()
mimic_test(test_hands LINKS mimic_hands mimic_testimages SOURCES unit/hands/hands_pipeline_test.cpp
  unit/hands/hands_derived_test.cpp unit/hands/hands_tracking_test.cpp)
target_compile_definitions(test_hands PRIVATE MIMIC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Test recordings (a hand photo moving over a depth plane) for the reader and extraction tests.
add_executable(make_test_recording tools/make_test_recording.cpp)
target_link_libraries(make_test_recording PRIVATE CLI11::CLI11 ${OpenCV_LIBS})
target_include_directories(make_test_recording SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# For tests/hands/refresh_oracle.sh: the derived images as PNG files.
add_executable(write_derived_images tools/write_derived_images.cpp)
target_link_libraries(write_derived_images PRIVATE mimic_testimages ${OpenCV_LIBS})
target_include_directories(write_derived_images SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
find_package(LibArchive REQUIRED)
# rosbag files with their chunks compressed (and edited) on the way, for the recording tests and
# the bag fuzzer (tests/support/bag_chunks.hpp).
add_library(mimic_testbags support/bag_chunks.cpp)
mimic_export_headers(mimic_testbags tests/support)
find_library(MIMIC_BZ2 bz2 REQUIRED)
find_library(MIMIC_ROSLZ4 roslz4 REQUIRED)
target_link_libraries(mimic_testbags PRIVATE ${MIMIC_BZ2} ${MIMIC_ROSLZ4})
mimic_warnings(mimic_testbags)
mimic_test(test_recording LINKS mimic_recording mimic_testbags LibArchive::LibArchive SOURCES unit/recording/archive_extract_test.cpp
  unit/recording/depth_align_test.cpp unit/recording/frame_pairing_test.cpp unit/recording/read_ahead_test.cpp
  unit/recording/recording_kind_test.cpp unit/recording/bag_structure_test.cpp unit/recording/frame_folder_test.cpp)
mimic_test(test_imageio LINKS mimic_imageio SOURCES unit/imageio/image_header_test.cpp)
target_compile_definitions(test_recording PRIVATE MIMIC_BAG_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/bag")
# A PostgreSQL for the tests that need one (tests/support/postgres.sh), started once and stopped
# by its pid; its URL in postgres/url.
set(MIMIC_TEST_POSTGRES ${CMAKE_CURRENT_BINARY_DIR}/postgres)
add_test(NAME postgres.start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/postgres.sh start ${MIMIC_TEST_POSTGRES})
add_test(NAME postgres.stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/postgres.sh stop ${MIMIC_TEST_POSTGRES})
set_tests_properties(postgres.start PROPERTIES FIXTURES_SETUP postgres TIMEOUT 120)
set_tests_properties(postgres.stop PROPERTIES FIXTURES_CLEANUP postgres)
set(MIMIC_POSTGRES_TEST_PROPERTIES FIXTURES_REQUIRED postgres ENVIRONMENT MIMIC_TEST_POSTGRES_URL_FILE=${MIMIC_TEST_POSTGRES}/url)
mimic_test(test_storage LINKS mimic_storage mimic_storage_sqlite mimic_storage_postgres SOURCES unit/storage/storage_test.cpp
  PROPERTIES ${MIMIC_POSTGRES_TEST_PROPERTIES})
mimic_test(test_server LINKS mimic_server mimic_storage_sqlite SOURCES unit/server/server_query_test.cpp unit/server/server_router_test.cpp
  unit/server/server_caching_test.cpp unit/server/server_negotiation_test.cpp unit/server/jobs_test.cpp
  unit/server/data_dir_test.cpp unit/server/job_worker_test.cpp unit/server/job_work_test.cpp unit/server/request_policy_test.cpp
  unit/server/version_memo_test.cpp)

# The layers are held by the build: probes that include a header of a layer above their library
# must fail to compile (tests/layers/check_layers.sh builds them; they are not part of `all`).
foreach(probe own_header:mimic_dmp core_includes_learn:mimic_core learn_includes_storage:mimic_features
              promp_includes_features:mimic_promp
              avoidance_includes_plan:mimic_avoidance dmp_includes_avoidance:mimic_dmp
              storage_includes_server:mimic_storage sim_includes_server:mimic_sim
              robot_includes_sim:mimic_robot robot_includes_server:mimic_robot server_includes_sim:mimic_server
              # server/'s own layers (server/CMakeLists.txt): http, metrics < data < jobs < app < routes, transport < grpc
              http_includes_app:mimic_server_http metrics_includes_http:mimic_server_metrics data_includes_http:mimic_server_data
              data_includes_jobs:mimic_server_data jobs_includes_http:mimic_server_jobs jobs_includes_app:mimic_server_jobs
              app_includes_routes:mimic_server_app app_includes_transport:mimic_server_app transport_includes_routes:mimic_server_transport
              routes_includes_transport:mimic_server_routes routes_includes_grpc:mimic_server_routes
              # core/'s own layers (core/CMakeLists.txt): geometry < the value types < csv < json; plot
              own_root_header:mimic_core_values geometry_includes_core:mimic_core_geometry
              core_values_includes_json:mimic_core_values core_values_includes_plot:mimic_core_values
              csv_includes_json:mimic_core_csv plot_includes_json:mimic_core_plot
              # storage/ (storage/CMakeLists.txt): the interface < sql < sqlite, postgres < open_store
              storage_interface_includes_sql:mimic_storage_interface sql_includes_sqlite:mimic_storage_sql
              sql_includes_open_store:mimic_storage_sql sqlite_includes_postgres:mimic_storage_sqlite
              app_includes_sqlite:mimic_server_app
              # learn/features/ (its CMakeLists.txt): hand, track < learn/features itself
              features_hand_includes_track:mimic_features_hand features_track_includes_hand:mimic_features_track
              features_hand_includes_features:mimic_features_hand
              # client/ (client/CMakeLists.txt): client/ < commands < commands/server < commands/offline
              client_support_includes_commands:mimic_client_support commands_includes_server:mimic_commands)
  string(REPLACE ":" ";" probe ${probe})
  list(GET probe 0 name)
  list(GET probe 1 lib)
  add_library(layer_probe_${name} OBJECT EXCLUDE_FROM_ALL layers/${name}.cpp)
  target_link_libraries(layer_probe_${name} PRIVATE ${lib})
endforeach()
add_test(NAME layers.an_include_of_a_layer_above_fails_to_build
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.sh ${CMAKE_BINARY_DIR})

# The wire contract: codec output validated against schema/ by an independent validator.
add_executable(emit_documents tools/emit_documents.cpp)
target_link_libraries(emit_documents PRIVATE mimic_features mimic_testsupport)
add_test(NAME schema.documents_match_json_schemas
  COMMAND ${CMAKE_COMMAND} -E env bash -c
    "d=$(mktemp -d) && $<TARGET_FILE:emit_documents> $d && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_documents.py ${MIMIC_ROOT}/schema $d; rc=$?; rm -rf $d; exit $rc")

# The CLI as a user runs it: outputs, and one-line errors that write nothing.
# mimic learn with several demonstrations: one skill, its report, outliers named and left out.
add_test(NAME cli.learn_together
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/learn_together_test.py $<TARGET_FILE:mimic> ${MIMIC_ROOT}/examples/pick-and-place.csv)
# mimic upload A B --learn and mimic versions learn --demo A --demo B against a mimicd.
add_test(NAME cli.versions_learn_from_demos
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/versions_learn_test.py $<TARGET_FILE:mimic> $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(cli.versions_learn_from_demos PROPERTIES TIMEOUT 300)
add_test(NAME cli.learn_rollout_and_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:mimic> ${MIMIC_ROOT}/examples/pick-and-place.csv)

# mimicd over HTTP on 127.0.0.1: every route against schema/openapi.yaml, restarts, lock, auth.
add_test(NAME api.mimicd_http
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_api.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(api.mimicd_http PROPERTIES TIMEOUT 300)
# Obstacles in trajectory requests: cleared by their margins or a 422 naming them; without, the same bytes.
add_test(NAME api.obstacles
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_obstacles_api.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(api.obstacles PROPERTIES TIMEOUT 300)
# Obstacles on mimic trajectory, rollout and execute (the scene gets them).
add_test(NAME cli.obstacles
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/obstacles_cli_test.py $<TARGET_FILE:mimic> $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(cli.obstacles PROPERTIES TIMEOUT 300)
# The served API document as tools read it: an independent validator (scripts/fetch_test_tools
# installs the pinned npm package into MIMIC_TEST_TOOLS_DIR), operationIds, tags, examples.
if(DEFINED ENV{MIMIC_CACHE_DIR})
  set(MIMIC_TEST_TOOLS_DEFAULT "$ENV{MIMIC_CACHE_DIR}/test-tools")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(MIMIC_TEST_TOOLS_DEFAULT "$ENV{XDG_CACHE_HOME}/mimic/test-tools")
else()
  set(MIMIC_TEST_TOOLS_DEFAULT "$ENV{HOME}/.cache/mimic/test-tools")
endif()
set(MIMIC_TEST_TOOLS_DIR "${MIMIC_TEST_TOOLS_DEFAULT}" CACHE PATH "The test suite's Node.js tools (scripts/fetch_test_tools)")
add_test(NAME api.openapi_document
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_openapi_document.py $<TARGET_FILE:mimicd> ${MIMIC_TEST_TOOLS_DIR})
# Every client command against real servers: each recording kind uploaded as its bytes say,
# --json, exit statuses, https with a path prefix, IPv6, bash completion.
add_test(NAME cli.client_commands
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/client_test.py $<TARGET_FILE:mimic> $<TARGET_FILE:mimicd>
    ${MIMIC_ROOT}/examples/pick-and-place.csv $<TARGET_FILE:make_test_recording> ${MIMIC_TESTDATA_DIR}/hands)
set_tests_properties(cli.client_commands PROPERTIES TIMEOUT 600)
# mimic admin migrate: SQLite -> PostgreSQL -> SQLite, verified by what mimicd serves.
add_test(NAME cli.admin_migrate_postgresql
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/admin_migrate_test.py $<TARGET_FILE:mimic> $<TARGET_FILE:mimicd>
    ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(cli.admin_migrate_postgresql PROPERTIES TIMEOUT 300 ${MIMIC_POSTGRES_TEST_PROPERTIES})
add_test(NAME cli.server_commands
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/server_cli_test.sh $<TARGET_FILE:mimic> $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(cli.server_commands PROPERTIES TIMEOUT 300)

# mimic hands as a user runs it: JSON, overlays, --video, one-line errors for bad input and models.
add_test(NAME cli.hands
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/hands_cli_test.py $<TARGET_FILE:mimic>
    ${MIMIC_ROOT}/schema ${MIMIC_TESTDATA_DIR}/hands ${MIMIC_MODELS_DIR})
set_tests_properties(cli.hands PROPERTIES TIMEOUT 300)

# Recordings in, hand tracks out (mimic track): every archive format and layout, geometry, bad input.
add_test(NAME recording.track_cli
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recording/track_cli_test.py $<TARGET_FILE:mimic>
    $<TARGET_FILE:make_test_recording> ${MIMIC_TESTDATA_DIR}/hands)
set_tests_properties(recording.track_cli PROPERTIES TIMEOUT 600)
add_test(NAME api.recordings
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_recordings_api.py $<TARGET_FILE:mimicd>
    $<TARGET_FILE:make_test_recording> ${MIMIC_TESTDATA_DIR}/hands)
set_tests_properties(api.recordings PROPERTIES TIMEOUT 600)
# A client made from the served OpenAPI document alone calls every route.
add_test(NAME api.generated_client
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_generated_client.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(api.generated_client PROPERTIES TIMEOUT 300)
# A version learned from several demos: lineage, spread, via-points, outliers (both backends).
add_test(NAME api.versions_from_demos
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_versions_from_demos.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
add_test(NAME api.versions_from_demos_postgresql
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_versions_from_demos.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(api.versions_from_demos PROPERTIES TIMEOUT 300)
set_tests_properties(api.versions_from_demos_postgresql PROPERTIES TIMEOUT 300 ${MIMIC_POSTGRES_TEST_PROPERTIES})
# A version's demos aligned on one clock (what the web explorer draws behind the band).
add_test(NAME api.aligned_demos
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_aligned_demos.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(api.aligned_demos PROPERTIES TIMEOUT 300)
# The same two API suites with mimicd on PostgreSQL (a database per server, tests/api/mimicd_harness.py).
add_test(NAME api.mimicd_http_postgresql
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_api.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
add_test(NAME api.recordings_postgresql
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_recordings_api.py $<TARGET_FILE:mimicd>
    $<TARGET_FILE:make_test_recording> ${MIMIC_TESTDATA_DIR}/hands)
set_tests_properties(api.mimicd_http_postgresql api.recordings_postgresql PROPERTIES TIMEOUT 600 ${MIMIC_POSTGRES_TEST_PROPERTIES})
# Three instances on one database and one recordings folder: round-robin uploads done once, a kill -9 mid-extraction.
add_test(NAME api.three_instances_postgresql
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/test_instances.py $<TARGET_FILE:mimicd>
    ${MIMIC_ROOT}/examples/pick-and-place.csv $<TARGET_FILE:make_test_recording> ${MIMIC_TESTDATA_DIR}/hands)
set_tests_properties(api.three_instances_postgresql PROPERTIES TIMEOUT 600 ${MIMIC_POSTGRES_TEST_PROPERTIES})
# Synthesized recordings with exact ground truth: the extraction's accuracy targets.
# Under a sanitizer (about 10x slower) a short run through every layout stands in for it, and the
# long loops run fewer rounds of the same code (the unsanitized build runs them whole).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(MIMIC_SYNTH_MODE --sanitized)
  set(MIMIC_REAL_PAIRS --pairs 2)
  set(MIMIC_KILL9_ROUNDS 15)
else()
  set(MIMIC_REAL_PAIRS --pairs 10)
  set(MIMIC_KILL9_ROUNDS 50)
endif()
add_test(NAME recording.synth_accuracy
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recording/synth_test.py $<TARGET_FILE:mimic> ${MIMIC_SYNTH_MODE})
set_tests_properties(recording.synth_accuracy PROPERTIES TIMEOUT 1200)
# RealSense .bag files written by python3-rosbag: compressions, encodings, unaligned depth, bad bags.
add_test(NAME recording.realsense_bag
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recording/bag_test.py $<TARGET_FILE:mimic>
    $<TARGET_FILE:make_test_recording> ${MIMIC_TESTDATA_DIR}/hands)
set_tests_properties(recording.realsense_bag PROPERTIES TIMEOUT 600)
# Real recordings (testdata/real): the 3D hand, its plausibility and the grasp held to facts of
# the scene, and a skill learned by mimicd from one of them.
add_test(NAME recording.real_demonstrations
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/real/real_recordings_test.py $<TARGET_FILE:mimic>
    $<TARGET_FILE:mimicd> ${MIMIC_TESTDATA_DIR}/real)
set_tests_properties(recording.real_demonstrations PROPERTIES TIMEOUT 900)

# The robot library: its limits, the joint path of a Cartesian path, the limit check, time scaling.
mimic_test(test_robot LINKS mimic_robot SOURCES unit/robot/robot_test.cpp unit/robot/gripper_shape_test.cpp unit/robot/held_grip_test.cpp)
# Trajectories within limits, randomized (random skills x start/goal pairs x durations), checked at 1 kHz.
mimic_test(test_plan LINKS mimic_plan SOURCES unit/plan/plan_property_test.cpp unit/plan/obstacle_plan_test.cpp)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")  # fewer random cases where every rollout is ~5x slower
  target_compile_definitions(test_plan PRIVATE MIMIC_SANITIZED)
endif()
# The simulator: the arm model against the DH table, finite differences and Bullet's dynamics.
mimic_test(test_sim LINKS mimic_sim SOURCES unit/sim/sim_model_test.cpp unit/sim/sim_control_test.cpp unit/sim/sim_reflex_test.cpp)
# The paper scene with the cup moved along the path: cleared by the margin on the simulated Panda
# when the request names it (plan/ and sim/ together); hit without.
mimic_test(test_sim_obstacles LINKS mimic_sim mimic_plan SOURCES unit/sim/obstacle_scene_test.cpp)
target_compile_definitions(test_sim_obstacles PRIVATE MIMIC_EXAMPLE_CSV="${MIMIC_ROOT}/examples/pick-and-place.csv")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")  # the simulator is ~5x slower there: fewer places
  target_compile_definitions(test_sim_obstacles PRIVATE MIMIC_SANITIZED)
endif()
# mimic execute as a user runs it: the paper's task from a synthesized video on the simulated Panda.
add_test(NAME sim.execute_paper_task
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sim/execute_test.py $<TARGET_FILE:mimic> $<TARGET_FILE:mimicd>
    ${MIMIC_ROOT}/schema ${MIMIC_SYNTH_MODE})
set_tests_properties(sim.execute_paper_task PROPERTIES TIMEOUT 900)

# Skills from the real recordings (default settings) for random start/goal pairs: every pair served
# within every limit at 1 kHz and executed without a reflex, 5 mm and 2 deg RMS, the toy held at
# the goal (issue 34's Done-when); the raw DMP stopped by a reflex (tests/robot/real_skills_test.py).
add_test(NAME robot.real_skills_within_limits
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/robot/real_skills_test.py $<TARGET_FILE:mimic> ${MIMIC_TESTDATA_DIR}/real ${MIMIC_REAL_PAIRS} --require-all)
set_tests_properties(robot.real_skills_within_limits PROPERTIES TIMEOUT 900)

# The paper's experiment end to end (tests/e2e/run.sh, the script the containers run too): curl
# uploads in every format, jobs, versions, alias, the three pairs executed on the simulated
# Panda, kill -9 and restart, export -> import. Left to the unsanitized build: under a sanitizer
# its four synthesized videos alone take over ten minutes; the sanitized suite covers the same
# code through api.*, recording.* and sim.execute_paper_task.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME e2e.paper_experiment
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run.sh --mimic $<TARGET_FILE:mimic> --mimicd $<TARGET_FILE:mimicd>)
  set_tests_properties(e2e.paper_experiment PROPERTIES TIMEOUT 900)
endif()

# The gRPC face from Python (code generated in the test from schema/proto) and from C++
# (grpc/cpp_contract.cpp): every RPC and its bad
# input, auth, health and reflection, the same doubles as REST, kill -9 during a streamed upload;
# mimic execute over grpc://; and examples/06_grpc_client.py.
add_executable(grpc_cpp_contract grpc/cpp_contract.cpp)
target_link_libraries(grpc_cpp_contract PRIVATE mimic_grpc_proto)
mimic_warnings(grpc_cpp_contract)
add_test(NAME grpc.contract
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/grpc/test_grpc.py $<TARGET_FILE:mimicd> $<TARGET_FILE:mimic> ${MIMIC_ROOT}/schema/proto
    ${MIMIC_ROOT}/examples/pick-and-place.csv ${MIMIC_ROOT}/examples/06_grpc_client.py $<TARGET_FILE:grpc_cpp_contract>)
set_tests_properties(grpc.contract PROPERTIES TIMEOUT 600)

# The web face's modules import only downwards: no circle among server/web/*.js (the router,
# app.js, imports the pages; they import page.js for the state they share, never the router).
add_test(NAME web.imports_without_a_circle
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web/check_imports.py ${MIMIC_ROOT}/server/web)

# The explorer's plots find their range by a loop, not by spreading every value as arguments.
add_test(NAME web.bounds_of_long_series COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/web/bounds_test.mjs)
add_test(NAME web.euler_through_gimbal_lock COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/web/euler_test.mjs)
# Beside them, each sample's rotation vector from the start (no singularity), and the generated
# Euler angles on the demonstration's branch, not 2 pi from it after gimbal lock (docs/web.md).
add_test(NAME web.rotation_vector_through_gimbal_lock COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/web/rotation_vector_test.mjs)
add_test(NAME web.euler_on_the_demos_branch COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/web/euler_branches_test.mjs)

# The web face in Debian's headless Chromium (tests/web/browser_test.mjs, playwright-core from
# MIMIC_TEST_TOOLS_DIR): upload, jobs, versions, the explorer against the API, an alias, a 401,
# every page at 1280x800 and 390x844 (screenshots in the build's web-screenshots/). The page is
# the same bytes in either build and its server routes run sanitized through api.*, so it is left
# to the unsanitized build.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME web.browser
    COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/web/browser_test.mjs --mimicd $<TARGET_FILE:mimicd> --mimic $<TARGET_FILE:mimic>
      --tools ${MIMIC_TEST_TOOLS_DIR} --csv ${MIMIC_ROOT}/examples/pick-and-place.csv --out ${CMAKE_BINARY_DIR}/web-screenshots)
  set_tests_properties(web.browser PROPERTIES TIMEOUT 600)
endif()

# docker/: the Dockerfile and compose file hold together with the repository and the e2e script.
# The libraries the binaries link are checked against the runtime package list in the build the
# image makes (gcc, release); a sanitized clang build links more (no --as-needed) and other runtimes.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(MIMIC_IMAGE_BINARIES $<TARGET_FILE:mimicd> $<TARGET_FILE:mimic>)
endif()
add_test(NAME docker.files_hold_together
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docker/check_docker_files.py ${MIMIC_ROOT} ${MIMIC_IMAGE_BINARIES})

# Fuzz harnesses and their seed corpora (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# Reliability (tests/reliability): hostile clients and limits; kill -9 at random points; a full disk.
add_test(NAME reliability.limits_and_abuse
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_limits.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(reliability.limits_and_abuse PROPERTIES TIMEOUT 300)
add_test(NAME reliability.kill9_loop
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_crash_safety.py $<TARGET_FILE:mimicd>
    $<TARGET_FILE:make_test_recording> ${MIMIC_TESTDATA_DIR}/hands ${MIMIC_KILL9_ROUNDS})
set_tests_properties(reliability.kill9_loop PROPERTIES TIMEOUT 1200)
add_test(NAME reliability.disk_full
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_disk_full.py $<TARGET_FILE:mimicd> ${MIMIC_ROOT}/examples/pick-and-place.csv)
set_tests_properties(reliability.disk_full PROPERTIES TIMEOUT 300)
# Issue 35's attacks against one server in one run (tests/reliability/hostile_files.py makes them).
add_test(NAME reliability.hostile_input
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_hostile_input.py $<TARGET_FILE:mimicd>
    ${MIMIC_ROOT}/examples/pick-and-place.csv ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/bag/plain.bag ${MIMIC_ROOT}/schema/proto)
set_tests_properties(reliability.hostile_input PROPERTIES TIMEOUT 600)
# PostgreSQL restarted under load and made read-only (a cluster of its own: it restarts it).
add_test(NAME reliability.postgres_restart
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability/test_postgres_restart.py $<TARGET_FILE:mimicd>
    ${MIMIC_ROOT}/examples/pick-and-place.csv ${CMAKE_CURRENT_SOURCE_DIR}/support/postgres.sh)
set_tests_properties(reliability.postgres_restart PROPERTIES TIMEOUT 300)

add_test(NAME docs.every_path_named_is_in_the_tree
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_paths.py ${MIMIC_ROOT})
# The README stays short (details in docs/), its links resolve and its map names the tree's folders.
add_test(NAME docs.readme_short_and_true
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme.py ${MIMIC_ROOT})

# scripts/flake-finder (the repeated runs beside a CPU load, docs/reliability.md) against a test
# folder of its own: pass rates, logs, -R, the load started and ended, exit statuses.
add_test(NAME scripts.flake_finder
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_flake_finder.py ${MIMIC_ROOT}/scripts/flake-finder)
set_tests_properties(scripts.flake_finder PROPERTIES TIMEOUT 300)
