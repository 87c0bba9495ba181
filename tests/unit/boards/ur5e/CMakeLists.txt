# Tests of boards/ur5e (label unit): the IEEE-754 conversions against the host's doubles, the RTDE
# codec against the byte layouts of ../shared/ref/rtde.md, and Ur5eBoard against a scripted
# controller (refusals, sub-cycles, missed and late packages, the registers it writes).
# Board <-> emulator interop lives in tests/unit/sim/devices/rtde.
haptos_test(ur5e_rtde_codec_test
  SOURCES ieee754_test.cpp rtde_codec_test.cpp
  DEPS haptos_ur5e_rtde
  LABELS unit)

if(TARGET haptos_ur5e)
  haptos_test(ur5e_board_test
    SOURCES ur5e_board_test.cpp fake_controller.cpp opto_link_test.cpp rtde_client_test.cpp
    DEPS haptos_ur5e
    LABELS unit)
  target_compile_definitions(ur5e_board_test PRIVATE
    HAPTOS_UR5E_SCRIPT="${PROJECT_SOURCE_DIR}/boards/ur5e/urscript/haptos_torque.script")
endif()

# The codec is firmware code: it must build for Cortex-M4F without soft-float doubles.
find_program(HAPTOS_ARM_NONE_EABI_GXX arm-none-eabi-g++)
find_program(HAPTOS_ARM_NONE_EABI_NM arm-none-eabi-nm)
if(HAPTOS_ARM_NONE_EABI_GXX AND HAPTOS_ARM_NONE_EABI_NM AND NOT HAPTOS_PLATFORM STREQUAL "mcu")
  set(_ur5e_m4_include "${PROJECT_SOURCE_DIR}/shared/include$<SEMICOLON>-I${PROJECT_SOURCE_DIR}/boards/ur5e/include")
  haptos_script_test(ur5e_rtde_cortex_m4f
    COMMAND ${CMAKE_COMMAND} -DNAME=ur5e_rtde
      -DCXX=${HAPTOS_ARM_NONE_EABI_GXX} -DNM=${HAPTOS_ARM_NONE_EABI_NM}
      -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4f_tu.cpp "-DINCLUDE=${_ur5e_m4_include}"
      -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/ur5e_rtde_cortex_m4f.o
      -P ${PROJECT_SOURCE_DIR}/toolchain/modules/HaptosCheckCortexM4F.cmake
    LABELS unit cross
    PASS_REGEX "ur5e_rtde: Cortex-M4F ok")
endif()

# haptos-fw's --board ur5e@...: one-line usage errors with exit status 2 (boards/linux parser).
if(TARGET haptos-fw)
  function(_ur5e_cli_test name status stderr_regex)
    haptos_script_test(cli.fw.ur5e_${name}
      COMMAND ${CMAKE_COMMAND} -DEXPECT_STATUS=${status} "-DEXPECT_STDERR=${stderr_regex}"
              -P ${PROJECT_SOURCE_DIR}/host/cli/check_cli.cmake -- $<TARGET_FILE:haptos-fw> ${ARGN}
      LABELS unit)
  endfunction()
  _ur5e_cli_test(wrong_robot 2 "a UR5e board needs --robot ur5e, got 'puma560'"
    --board ur5e@127.0.0.1 --robot puma560)
  _ur5e_cli_test(bad_option 2 "--board: ur5e@: unknown option 'turbo=1'" --board ur5e@127.0.0.1,turbo=1)
  _ur5e_cli_test(bad_host 2 "--board: ur5e@: host is not an IPv4 address" --board ur5e@1.2.3:5)
  _ur5e_cli_test(rate 2 "--rate 1200: the UR5e board needs a multiple of the robot.s 500 Hz"
    --board ur5e@127.0.0.1:9 --rate 1200)
  _ur5e_cli_test(nobody_listens 1 "haptos-fw: board ur5e@127.0.0.1:9: ur5e board: RTDE connect"
    --board ur5e@127.0.0.1:9 --lockstep --duration 0.1)
endif()
