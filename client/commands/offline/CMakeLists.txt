# client/commands/offline: the commands that run here: learn, rollout, hands, track, synth,
# execute (on the simulated Panda) and admin (copying libraries between stores).
add_library(mimic_commands_offline learn.cpp rollout.cpp hands.cpp track.cpp synth.cpp execute.cpp admin.cpp learn_together.cpp)
mimic_export_headers(mimic_commands_offline client/commands/offline)
target_link_libraries(mimic_commands_offline PUBLIC mimic_commands PRIVATE mimic_commands_server mimic_features
  mimic_hands mimic_imageio mimic_extract mimic_synth mimic_sim mimic_storage mimic_recording mimic_plan mimic_promp)
mimic_warnings(mimic_commands_offline)
