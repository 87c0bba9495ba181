# Tests of firmware/tools/coupling (label unit): every *_test.cpp here (globbed).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(tool_coupling_test
    SOURCES ${_tests}
    DEPS haptos_tool_coupling
    LABELS unit)
endif()
