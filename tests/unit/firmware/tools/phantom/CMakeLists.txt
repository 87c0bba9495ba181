# Tests of firmware/tools/phantom (label unit): every *_test.cpp here (globbed). Firmware only (no
# twin): they also run cross-compiled under qemu-aarch64. Against the twin and in closed loop:
# tests/unit/sim/twins/phantom.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_tests)
  haptos_test(tool_phantom_test
    SOURCES ${_tests}
    DEPS haptos_tool_phantom
    LABELS unit)
endif()
