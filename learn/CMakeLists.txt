# learn: from demonstrations to skills (camera models, hand features, filters, DMPs, readers).
add_library(mimic_learn
  camera.cpp
  depth_lookup.cpp
  hand_features.cpp
  hand_fit.cpp
  grasp_schedule.cpp
  track_plausibility.cpp
  gap_filling.cpp
  mean_filter.cpp
  finite_difference.cpp
  demonstration.cpp
  learn_from.cpp
  dmp/basis.cpp
  dmp/fit.cpp
  dmp/skill_model.cpp
  dmp/step_map.cpp
  dmp/spatial_scaling.cpp
  dmp/euler_angles.cpp
  dmp/rollout.cpp
  dmp/learn_skill.cpp
  recording/trajectory_csv.cpp
  track_plot.cpp)
target_link_libraries(mimic_learn PUBLIC mimic_core)
mimic_warnings(mimic_learn)

# learn/tflite: the model runner. Optimized even in Debug builds of the rest (an unoptimized
# convolution is 50x slower).
add_library(mimic_tflite
  tflite/model_file.cpp
  tflite/model.cpp
  tflite/session.cpp
  tflite/memory_plan.cpp
  tflite/thread_pool.cpp
  tflite/gemm.cpp
  tflite/kernels_conv.cpp
  tflite/kernels_basic.cpp)
target_include_directories(mimic_tflite PUBLIC ${MIMIC_ROOT})
target_link_libraries(mimic_tflite PUBLIC Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(mimic_tflite PRIVATE Threads::Threads)
target_compile_options(mimic_tflite PRIVATE -O3 -ffp-contract=fast)
mimic_warnings(mimic_tflite)

# learn/hands: MediaPipe Hands' pipeline on the runner (no OpenCV: it reads pixels through
# RgbView), plus image files and overlays through OpenCV's codecs.
find_package(OpenSSL REQUIRED)
add_library(mimic_hands
  hands/image_to_tensor.cpp
  hands/palm_detection.cpp
  hands/roi.cpp
  hands/hand_models.cpp
  hands/hand_landmarker.cpp)
target_link_libraries(mimic_hands PUBLIC mimic_core mimic_tflite PRIVATE OpenSSL::Crypto)
target_compile_definitions(mimic_hands PRIVATE MIMIC_MODELS_DIR_DEFAULT="${MIMIC_MODELS_DIR}")
mimic_warnings(mimic_hands)

add_library(mimic_imageio hands/image_file.cpp)
target_link_libraries(mimic_imageio PUBLIC mimic_core PRIVATE ${OpenCV_LIBS})
target_include_directories(mimic_imageio SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
mimic_warnings(mimic_imageio)

# Recordings (folder-of-frames archives, mimic.json) and extraction: frames -> HandTrack.
find_package(LibArchive REQUIRED)
add_library(mimic_extract
  recording/archive_extract.cpp
  recording/recording_config.cpp
  recording/frame_folder.cpp
  recording/open_recording.cpp
  recording/read_ahead.cpp
  recording/depth_align.cpp
  recording/frame_pairing.cpp
  recording/realsense_bag.cpp
  recording/bag_structure.cpp
  extraction.cpp)
# rosbag_storage from Debian, found by hand: its CMake config needs catkin's python and omits
# libraries, and its pkg-config file needs a missing pluginlib.pc (docs/libraries.md).
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(ROS_${lib} ${lib} REQUIRED)
  list(APPEND ROSBAG_LIBRARIES ${ROS_${lib}})
endforeach()
target_link_libraries(mimic_extract PUBLIC mimic_learn mimic_hands mimic_imageio
  PRIVATE LibArchive::LibArchive ${OpenCV_LIBS} ${ROSBAG_LIBRARIES})
target_include_directories(mimic_extract SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${ROSBAG_INCLUDE_DIR}
  /usr/include/pluginlib /usr/include/class_loader /usr/include/rcutils /usr/include/rcpputils /usr/include/ament_index_cpp)
mimic_warnings(mimic_extract)

# learn/synth: synthesized RGB-D demonstrations with exact ground truth (mimic synth).
add_library(mimic_synth synth/hand_model.cpp synth/renderer.cpp synth/scripts.cpp synth/synth_writer.cpp)
target_link_libraries(mimic_synth PUBLIC mimic_learn mimic_extract PRIVATE Threads::Threads LibArchive::LibArchive ${OpenCV_LIBS})
target_include_directories(mimic_synth SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The sphere tracer is the test suite's hottest loop: optimized in every build (the sanitizer
# preset compiles the rest at -O1 to keep its build short).
target_compile_options(mimic_synth PRIVATE -O2)
mimic_warnings(mimic_synth)
