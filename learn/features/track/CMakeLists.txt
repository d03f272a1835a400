# learn/features/track: a hand track over time: plausibility, gap filling, the mean filter, the
# jitter measure and the paper's Fig. 4 of a track.
add_library(mimic_features_track track_plausibility.cpp gap_filling.cpp mean_filter.cpp track_jitter.cpp track_plot.cpp)
mimic_export_headers(mimic_features_track learn/features/track)
target_link_libraries(mimic_features_track PUBLIC mimic_core)
mimic_warnings(mimic_features_track)
