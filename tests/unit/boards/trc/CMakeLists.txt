# Tests of boards/trc: conversions, register map vs README, spec parsers, backend refusals and the
# TrcBoard's register traffic against a recording fake port. Driver <-> emulator tests live in
# tests/unit/sim/devices/trc.
haptos_test(trc_unit_tests
  SOURCES conversions_test.cpp registers_readme_test.cpp spec_test.cpp trc_board_test.cpp
  DEPS haptos_trc_core
  LABELS unit)
target_compile_definitions(trc_unit_tests PRIVATE
  HAPTOS_TRC_README="${PROJECT_SOURCE_DIR}/boards/trc/README.md")
if(TARGET haptos_trc)
  haptos_test(trc_backend_tests SOURCES backend_test.cpp DEPS haptos_trc LABELS unit)
endif()

# The firmware side must build for Cortex-M4F (DESIGN §3): one translation unit of haptos_ft and
# haptos_trc_core through the same check as the wire headers, with this folder's include paths.
find_program(HAPTOS_ARM_NONE_EABI_GXX arm-none-eabi-g++)
find_program(HAPTOS_ARM_NONE_EABI_NM arm-none-eabi-nm)
if(HAPTOS_ARM_NONE_EABI_GXX AND HAPTOS_ARM_NONE_EABI_NM AND NOT HAPTOS_PLATFORM STREQUAL "mcu")
  # The check script expands -I${INCLUDE}; a list adds one -I per folder.
  set(_trc_m4_include "${PROJECT_SOURCE_DIR}/shared/include")
  foreach(dir boards/common/include boards/ft/include boards/trc/include)
    string(APPEND _trc_m4_include "$<SEMICOLON>-I${PROJECT_SOURCE_DIR}/${dir}")
  endforeach()
  haptos_script_test(trc_firmware_cortex_m4f
    COMMAND ${CMAKE_COMMAND} -DNAME=trc_firmware
      -DCXX=${HAPTOS_ARM_NONE_EABI_GXX} -DNM=${HAPTOS_ARM_NONE_EABI_NM}
      -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4f_tu.cpp "-DINCLUDE=${_trc_m4_include}"
      -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/trc_firmware_cortex_m4f.o
      -P ${PROJECT_SOURCE_DIR}/toolchain/modules/HaptosCheckCortexM4F.cmake
    LABELS unit cross
    PASS_REGEX "trc_firmware: Cortex-M4F ok")
endif()
