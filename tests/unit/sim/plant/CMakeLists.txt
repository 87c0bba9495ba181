# Tests of sim/plant against sim/model (the KDL-checked double-precision twin) and against physics:
# energy, equilibria, friction and brake limits, torque saturation, hard stops, integrator order.
set(models_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../../../shared/models)

foreach(t plant_dynamics plant_friction plant_integrator)
  haptos_test(${t}_test SOURCES ${t}_test.cpp DEPS haptos_sim_plant LABELS unit)
  target_compile_definitions(${t}_test PRIVATE HAPTOS_MODELS_DIR="${models_dir}")
  target_include_directories(${t}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
