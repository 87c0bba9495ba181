# Tests of sim/devices/rtde (label unit): the emulated controller's cycle, the RTDE server's
# conformance to ../shared/ref/rtde.md from a raw TCP client, and Ur5eBoard <-> server interop over
# loopback. Label hil: haptos-fw with the gravity tool holding the emulated UR5e over RTDE.
haptos_test(sim_rtde_test
  SOURCES controller_test.cpp conformance_test.cpp
  DEPS haptos_sim_rtde
  LABELS unit)
target_compile_definitions(sim_rtde_test PRIVATE
  HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")

if(TARGET haptos_ur5e)
  haptos_test(sim_rtde_interop_test
    SOURCES interop_test.cpp
    DEPS haptos_sim_rtde haptos_ur5e
    LABELS unit)
  target_compile_definitions(sim_rtde_interop_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()

if(TARGET haptos-fw AND TARGET haptos-ursim)
  haptos_test(ur5e_gravity_hil_test
    SOURCES gravity_hil_test.cpp
    DEPS haptos_sim_link haptos_sim_ur_scenario
    LABELS hil
    TIMEOUT 180)
  target_compile_definitions(ur5e_gravity_hil_test PRIVATE
    HAPTOS_FW_PATH="$<TARGET_FILE:haptos-fw>" HAPTOS_URSIM_PATH="$<TARGET_FILE:haptos-ursim>"
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
  add_dependencies(ur5e_gravity_hil_test haptos-fw haptos-ursim)
endif()

# haptos-ursim's command line: one-line errors, exit status 2.
if(TARGET haptos-ursim)
  function(_ursim_cli_test name status stderr_regex)
    haptos_script_test(cli.ursim.${name}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_STATUS=${status} "-DEXPECT_STDERR=${stderr_regex}"
              -P ${PROJECT_SOURCE_DIR}/host/cli/check_cli.cmake -- $<TARGET_FILE:haptos-ursim> ${ARGN}
      LABELS unit)
  endfunction()
  _ursim_cli_test(bad_q0 2 "haptos-ursim: --q0: expected 6 values, got 2" --q0 1,2)
  _ursim_cli_test(bad_number 2 "haptos-ursim: --q0: 'x' is not a number" --q0 1,2,3,4,5,x)
  _ursim_cli_test(bad_version 2 "haptos-ursim: --controller-version: expected major.minor.bugfix.build"
    --controller-version 5.23)
  _ursim_cli_test(bad_gravity 2 "haptos-ursim: --controller-gravity" --controller-gravity maybe)
  _ursim_cli_test(unknown_flag 2 "haptos-ursim: .*--turbo" --turbo)
  _ursim_cli_test(scenario_needs_fw 2 "haptos-ursim: --scenario needs --fw PATH" --scenario x.toml)
  _ursim_cli_test(unreadable_scenario 2 "haptos-ursim: /nonexistent/s.toml: cannot read"
    --scenario /nonexistent/s.toml --fw /bin/true)
  _ursim_cli_test(missing_models 1 "haptos-ursim: .*ur5e.drive.toml" --models-dir /nonexistent --duration 0.01)
endif()

# The UR5e scenario format of haptos-ursim --scenario (sim/scenarios/ur5e/README.md).
haptos_test(sim_ur_scenario_test
  SOURCES ur_scenario_test.cpp
  DEPS haptos_sim_ur_scenario
  LABELS unit)
target_compile_definitions(sim_ur_scenario_test PRIVATE
  HAPTOS_UR_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios/ur5e")
