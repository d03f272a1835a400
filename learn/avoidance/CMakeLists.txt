# learn/avoidance: obstacle avoidance for DMP rollouts (docs/dmp.md#coupling-terms,
# docs/obstacles.md): the coupling term that steers a rollout around the obstacles a request
# names (through learn/dmp/coupling.hpp, the rollout's seam), the detour a plan adds to a rollout
# where steering cannot clear one, and the clearance a trajectory's gripper keeps from each. Core's obstacles and gripper shape below it; no robot, no I/O.
add_library(mimic_avoidance
  obstacle_coupling.cpp
  detour.cpp
  clearance.cpp)
mimic_export_headers(mimic_avoidance learn/avoidance)
target_link_libraries(mimic_avoidance PUBLIC mimic_dmp mimic_core)
mimic_warnings(mimic_avoidance)
