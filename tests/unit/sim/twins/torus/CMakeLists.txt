# Tests of the torus tool against its double twin (label unit, build machine only): *_test.cpp here.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(twin_torus_test
    SOURCES ${_tests}
    DEPS haptos_tool_torus haptos_twin_torus
    LABELS unit)
  target_compile_definitions(twin_torus_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
