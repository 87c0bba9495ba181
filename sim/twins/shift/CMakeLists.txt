# The double-precision twin of the shift tool (host): every source in src/ (globbed): the pattern
# in double, its place on the torus, and the corner-stability rig (firmware servo_step against
# sim/plant) with its sweep program haptos-shift-sweep.
find_package(CLI11 REQUIRED)
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_sources)
  haptos_host_library(haptos_twin_shift
    SOURCES ${_sources}
    DEPS haptos_model haptos_sim_plant haptos_servo_config haptos_tool_shift)
  target_include_directories(haptos_twin_shift PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  haptos_executable(haptos-shift-sweep
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tools/sweep_main.cpp
    DEPS haptos_twin_shift CLI11::CLI11)
  target_compile_definitions(haptos-shift-sweep PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
