# Tests of the phantom tool against its double twin (label unit, build machine only): *_test.cpp here.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(twin_phantom_test
    SOURCES ${_tests}
    DEPS haptos_tool_phantom haptos_twin_phantom
    LABELS unit)
  target_compile_definitions(twin_phantom_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
