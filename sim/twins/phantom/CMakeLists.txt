# The double-precision twin of the phantom tool (host): every source in src/ (globbed).
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_sources)
  haptos_host_library(haptos_twin_phantom
    SOURCES ${_sources}
    DEPS haptos_model)
  target_include_directories(haptos_twin_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
