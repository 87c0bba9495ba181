# The double-precision twin of the PHANToM tools (host): every source in src/ (globbed) — the
# kernels' twins and the emulated interface card (with the thermal model's twin).
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_sources)
  haptos_host_library(haptos_twin_phantom
    SOURCES ${_sources}
    DEPS haptos_model haptos_phantom_core)
  target_include_directories(haptos_twin_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
