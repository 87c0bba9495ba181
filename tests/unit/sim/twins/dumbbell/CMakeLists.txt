# Tests of the dumbbell tool against its double twin (label unit, build machine only): *_test.cpp here.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(twin_dumbbell_test
    SOURCES ${_tests}
    DEPS haptos_tool_dumbbell haptos_twin_dumbbell
    LABELS unit)
  target_compile_definitions(twin_dumbbell_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
