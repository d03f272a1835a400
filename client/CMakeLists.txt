# client: the mimic command line.
add_executable(mimic
  main.cpp
  cli_values.cpp
  files.cpp
  commands/learn.cpp
  commands/rollout.cpp)
target_link_libraries(mimic PRIVATE mimic_learn CLI11::CLI11)
mimic_warnings(mimic)
