# Tests of boards/linux (label unit): the platform (deadline sleeps, compute histogram), the
# --config parser, haptos-fw in lockstep and real time against a fake simulator, and the command
# line's one-line errors with exit status 2.
haptos_test(linux_platform_test
  SOURCES platform_test.cpp
  DEPS haptos_linux_platform
  LABELS unit)

if(HAPTOS_PLATFORM STREQUAL "host")
  haptos_test(fw_config_test
    SOURCES fw_config_test.cpp
    DEPS haptos_fw_process
    LABELS unit)

  haptos_test(fw_process_test
    SOURCES fw_lockstep_test.cpp fw_child.cpp
    DEPS haptos_sim_link haptos_safety
    LABELS unit
    TIMEOUT 120)
  target_compile_definitions(fw_process_test PRIVATE HAPTOS_FW_PATH="$<TARGET_FILE:haptos-fw>")
  add_dependencies(fw_process_test haptos-fw)

  set(_fw $<TARGET_FILE:haptos-fw>)
  set(_sim --board sim@127.0.0.1:9)
  function(_fw_cli_test name status stderr_regex)
    haptos_script_test(cli.fw.${name}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_STATUS=${status} "-DEXPECT_STDERR=${stderr_regex}"
              -P ${PROJECT_SOURCE_DIR}/host/cli/check_cli.cmake -- ${_fw} ${ARGN}
      LABELS unit)
  endfunction()
  _fw_cli_test(no_board 2 "haptos-fw: --board is required")
  _fw_cli_test(bad_board 2 "--board: expected sim@HOST:PORT or trc:" --board usb0)
  _fw_cli_test(bad_sim_host 2 "--board: host is not an IPv4 address" --board sim@1.2.3:5)
  _fw_cli_test(bad_trc_spec 2 "--board: trc" --board trc:floppy@0)
  _fw_cli_test(rate_too_high 2 "--rate: Value 5000 not in range" ${_sim} --rate 5000)
  _fw_cli_test(rate_below_model 2 "--rate 500: the servo model runs at 1000..4000 Hz" ${_sim} --rate 500)
  _fw_cli_test(unknown_tool 2 "--tool: unknown tool 'torus9' \\(known: idle, gravity, wall" ${_sim} --tool torus9)
  _fw_cli_test(unknown_robot 2 "--robot: unknown robot 'kuka'" ${_sim} --robot kuka)
  _fw_cli_test(bad_telemetry 2 "--telemetry: expected udp://HOST:PORT, got 'tcp://1.2.3.4:5'" ${_sim} --telemetry tcp://1.2.3.4:5)
  _fw_cli_test(bad_control_port 2 "--control: port is not a number 0..65535" ${_sim} --control udp://127.0.0.1:99999)
  _fw_cli_test(zero_decimation 2 "--telemetry-decimation" ${_sim} --telemetry-decimation 0)
  _fw_cli_test(negative_duration 2 "--duration" ${_sim} --duration -1)
  _fw_cli_test(unknown_flag 2 "haptos-fw: .*--turbo" ${_sim} --turbo)
  _fw_cli_test(missing_config 2 "no_such.toml" ${_sim} --config ${CMAKE_CURRENT_BINARY_DIR}/no_such.toml)
  _fw_cli_test(deadman_on_sim 2 "--deadman: only a real TRC card" ${_sim} --deadman lpt@0x379:7)
endif()
