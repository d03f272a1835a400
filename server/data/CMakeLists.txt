# server/data: what mimicd keeps beside the database: the data folder (layout, lock,
# content-addressed recordings), a recording's frames with its track drawn, and the in-memory
# caches of compiled skills, planned trajectories and parsed distributions. No HTTP: a frame past the end is
# FrameNotFound, which the App answers as a 404.
add_library(mimic_server_data data_dir.cpp demo_frames.cpp)
mimic_export_headers(mimic_server_data server/data)
target_link_libraries(mimic_server_data PUBLIC mimic_core mimic_dmp mimic_plan PRIVATE mimic_imageio mimic_recording OpenSSL::Crypto)
mimic_warnings(mimic_server_data)
