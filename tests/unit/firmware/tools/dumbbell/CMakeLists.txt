# Tests of firmware/tools/dumbbell (label unit): every *_test.cpp here (globbed).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(tool_dumbbell_test
    SOURCES ${_tests}
    DEPS haptos_tool_dumbbell
    LABELS unit)
endif()
