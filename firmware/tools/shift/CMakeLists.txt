# The shift virtual tool (firmware, fixed point): every source in src/ (globbed).
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_sources)
  haptos_firmware_library(haptos_tool_shift
    SOURCES ${_sources}
    DEPS haptos_tool_torus haptos_tools haptos_runtime haptos_robot haptos::shared)
  target_include_directories(haptos_tool_shift PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
