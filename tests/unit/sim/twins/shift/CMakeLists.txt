# Tests of the shift tool against its double twin (label unit, build machine only): *_test.cpp here.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(twin_shift_test
    SOURCES ${_tests}
    DEPS haptos_tool_shift haptos_twin_shift
    LABELS unit)
  target_compile_definitions(twin_shift_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
