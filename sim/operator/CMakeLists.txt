# haptos_sim_operator: the hand (task-space spring-damper toward a scripted path, scripted wrenches,
# hand-off segments) and the dead-man switch timeline (README.md). Host side.
haptos_host_library(haptos_sim_operator
  SOURCES
    src/operator_model.cpp
    src/reference_path.cpp
  DEPS haptos_model haptos_shared)
target_include_directories(haptos_sim_operator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
