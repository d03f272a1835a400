# learn/hands: MediaPipe Hands' pipeline on the runner. No OpenCV: it reads pixels through
# RgbView (core/image.hpp).
find_package(OpenSSL REQUIRED)
add_library(mimic_hands
  image_to_tensor.cpp
  palm_detection.cpp
  roi.cpp
  hand_models.cpp
  hand_landmarker.cpp)
mimic_export_headers(mimic_hands learn/hands)
target_link_libraries(mimic_hands PUBLIC mimic_core mimic_tflite PRIVATE OpenSSL::Crypto)
target_compile_definitions(mimic_hands PRIVATE MIMIC_MODELS_DIR_DEFAULT="${MIMIC_MODELS_DIR}")
mimic_warnings(mimic_hands)
