# The emulated UR5e controller (README.md): the arm, registers, modes and protections, the shipped
# URScript program's behaviour, and an RTDE server UR's own clients can talk to; haptos-ursim
# serves it. Host side (STL, Eigen, exceptions); the wire codec is the board's (boards/ur5e).
haptos_host_library(haptos_sim_rtde
  SOURCES
    src/ur5e_controller.cpp
    src/variables.cpp
    src/rtde_session.cpp
    src/rtde_server.cpp
  DEPS haptos_ur5e_rtde haptos_sim_plant)

# The lockstep HIL scenario runner of haptos-ursim --scenario (sim/scenarios/ur5e/README.md).
find_package(tomlplusplus REQUIRED)
haptos_host_library(haptos_sim_ur_scenario
  SOURCES
    src/ur_scenario.cpp
    src/ur_scenario_run.cpp
    src/ur_scenario_checks.cpp
  DEPS haptos_sim_rtde haptos_sim_operator haptos_sim_optoforce haptos_sim_link haptos_recording
       haptos_tool_coupling haptos_sim_scenario tomlplusplus::tomlplusplus)
target_include_directories(haptos_sim_rtde PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(HAPTOS_PLATFORM STREQUAL "host")
  find_package(CLI11 REQUIRED)
  haptos_executable(haptos-ursim SOURCES src/ursim_main.cpp
    DEPS haptos_sim_rtde haptos_sim_ur_scenario CLI11::CLI11)
  target_compile_definitions(haptos-ursim PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
  # As for haptos-fw (boards/linux): a false positive inside CLI11's inlined string splitting.
  target_compile_options(haptos-ursim PRIVATE -Wno-null-dereference)
endif()
