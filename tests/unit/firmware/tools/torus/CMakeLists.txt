# Tests of firmware/tools/torus (label unit): every *_test.cpp here (globbed).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(tool_torus_test
    SOURCES ${_tests}
    DEPS haptos_tool_torus
    LABELS unit)
endif()
