# learn/imageio: image files and overlays through OpenCV's codecs (mimic hands, the tests), and the
# sizes image headers declare (checked before a decoder runs on untrusted frames).
add_library(mimic_imageio image_file.cpp image_header.cpp thumbnail.cpp)
mimic_export_headers(mimic_imageio learn/imageio)
target_link_libraries(mimic_imageio PUBLIC mimic_core PRIVATE ${OpenCV_LIBS})
target_include_directories(mimic_imageio SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
mimic_warnings(mimic_imageio)
