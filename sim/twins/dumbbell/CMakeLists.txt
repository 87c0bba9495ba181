# The double-precision twin of the dumbbell tool (host): every source in src/ (globbed).
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_sources)
  haptos_host_library(haptos_twin_dumbbell
    SOURCES ${_sources}
    DEPS haptos_model haptos_tool_dumbbell)
  target_include_directories(haptos_twin_dumbbell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  add_subdirectory(tools)  # haptos-dumbbell-sweep (dbtool)
endif()
