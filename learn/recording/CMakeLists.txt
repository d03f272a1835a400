# learn/recording: RGB-D recordings as frames (RealSense bags; folder-of-frames archives with
# mimic.json), decoded, depth aligned, colour paired with depth.
find_package(LibArchive REQUIRED)
add_library(mimic_recording
  archive_extract.cpp
  recording_kind.cpp
  recording_config.cpp
  frame_folder.cpp
  open_recording.cpp
  read_ahead.cpp
  depth_align.cpp
  frame_pairing.cpp
  realsense_bag.cpp
  bag_structure.cpp)
mimic_export_headers(mimic_recording learn/recording)
# rosbag_storage from Debian, found by hand: its CMake config needs catkin's python and omits
# libraries, and its pkg-config file needs a missing pluginlib.pc (docs/libraries.md).
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
# roslz4 and bz2: the chunk check decompresses chunks as rosbag_storage will (bag_structure.hpp).
foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge roslz4 bz2)
  find_library(ROS_${lib} ${lib} REQUIRED)
  list(APPEND ROSBAG_LIBRARIES ${ROS_${lib}})
endforeach()
target_link_libraries(mimic_recording PUBLIC mimic_core
  PRIVATE mimic_imageio LibArchive::LibArchive ${OpenCV_LIBS} ${ROSBAG_LIBRARIES})
target_include_directories(mimic_recording SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${ROSBAG_INCLUDE_DIR}
  /usr/include/pluginlib /usr/include/class_loader /usr/include/rcutils /usr/include/rcpputils /usr/include/ament_index_cpp)
mimic_warnings(mimic_recording)
