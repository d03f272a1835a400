# learn: from demonstrations to skills, one library per folder. Inside learn, each layer uses
# only those listed before it (the same order as docs/conventions.md#layers):
#   dmp (DMPs)  <-  features (hand tracks -> demonstrations -> skills)
#   tflite (the model runner)  <-  hands (MediaPipe Hands)
#   imageio (image files, OpenCV)   recording (RGB-D recordings)
#   extraction (recording -> hand track)  <-  synth (synthesized recordings)
add_subdirectory(dmp)
add_subdirectory(features)
add_subdirectory(tflite)
add_subdirectory(hands)
add_subdirectory(imageio)
add_subdirectory(recording)
add_subdirectory(extraction)
add_subdirectory(synth)
