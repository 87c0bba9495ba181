# Tests of firmware/tools/phantom (label unit): every *_test.cpp here (globbed).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(tool_phantom_test
    SOURCES ${_tests}
    DEPS haptos_tool_phantom
    LABELS unit)
endif()
