# Board benchmarks: the RTDE round trip of the UR5e board against the emulated controller.
if(TARGET haptos_ur5e AND TARGET haptos_sim_rtde)
  haptos_bench(rtde_bench SOURCES rtde_bench.cpp DEPS haptos_ur5e haptos_sim_rtde)
  if(TARGET rtde_bench)
    target_compile_definitions(rtde_bench PRIVATE
      HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
  endif()
endif()
