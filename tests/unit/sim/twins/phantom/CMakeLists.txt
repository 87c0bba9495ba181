# Tests of the phantom tools against their double twin and in closed loop with the double
# PHANToM plant (label unit, build machine only): *_test.cpp here plus the rig support.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(twin_phantom_test
    SOURCES ${_tests} ${CMAKE_CURRENT_SOURCE_DIR}/phantom_rig.cpp
    DEPS haptos_tool_phantom haptos_twin_phantom haptos_phantom_core haptos_servo_config
         haptos_sim_plant
    LABELS unit)
  target_compile_definitions(twin_phantom_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
