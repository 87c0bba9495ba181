# haptos_sim_plant: the simulated arm in double precision — rigid bodies, armature, friction with
# stiction, amplifier torque limits, brakes, joint hard stops — integrated at >= 10 kHz substeps
# (README.md). Host side (Eigen, exceptions).
haptos_host_library(haptos_sim_plant
  SOURCES
    src/plant_model.cpp
    src/plant_state.cpp
    src/plant_step.cpp
    src/stiction.cpp
  DEPS haptos_model)
target_include_directories(haptos_sim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
