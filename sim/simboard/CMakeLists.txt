# haptos-simboard: the sim board process (brief item 4): scenario → lockstep run against haptos-fw
# → recording.htrec, plant.csv, summary.json. It finds haptos-fw beside itself in the build tree.
find_package(CLI11 REQUIRED)

# The checks and outputs alone (unit-tested without a plant or a firmware).
haptos_host_library(haptos_simboard_checks
  SOURCES
    src/expectations.cpp
    src/fault_injector.cpp
    src/outputs.cpp
    src/tool_checks.cpp
    src/checks_torus.cpp
    src/checks_dumbbell.cpp
    src/checks_shift.cpp
    src/checks_phantom.cpp
    src/checks_phantom_contact.cpp
    src/checks_phantom_guidance.cpp
  DEPS haptos_sim_scenario haptos_tools haptos_safety haptos_tool_phantom haptos_twin_phantom
       haptos_tool_torus haptos_twin_torus
       haptos_twin_dumbbell
       haptos_twin_shift)
target_include_directories(haptos_simboard_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(haptos_simboard_checks PRIVATE
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")

haptos_host_library(haptos_simboard_core
  SOURCES
    src/bench_report.cpp
    src/board_rig_phantom.cpp
    src/board_rig_trc.cpp
    src/firmware_process.cpp
    src/operator_setup.cpp
    src/run.cpp
  DEPS haptos_simboard_checks haptos_sim_plant haptos_sim_operator haptos_sim_ati haptos_sim_trc
       haptos_sim_phantom haptos_phantom_sim haptos_sim_link haptos_recording haptos_servo_config)

haptos_executable(haptos-simboard
  SOURCES src/main.cpp
  DEPS haptos_simboard_core CLI11::CLI11)

# haptos-fw is built in boards/linux (processed before sim/); its path relative to this program.
if(TARGET haptos-fw)
  get_target_property(_fw_dir haptos-fw BINARY_DIR)
else()
  set(_fw_dir ${PROJECT_BINARY_DIR}/boards/linux)
endif()
file(RELATIVE_PATH _fw_rel ${CMAKE_CURRENT_BINARY_DIR} ${_fw_dir}/haptos-fw)
target_compile_definitions(haptos-simboard PRIVATE
  HAPTOS_FIRMWARE_RELATIVE="${_fw_rel}"
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
