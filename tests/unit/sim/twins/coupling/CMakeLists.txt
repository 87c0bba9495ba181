# Tests of the coupling tool against its double twin and in closed loop with the double UR5e plant
# (label unit, build machine only): every *_test.cpp here.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(twin_coupling_test
    SOURCES ${_tests}
    DEPS haptos_tool_coupling haptos_twin_coupling haptos_sim_plant haptos_servo_config
    LABELS unit)
  target_compile_definitions(twin_coupling_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
