# cmake -DQEMU=<qemu-system-arm> -DMACHINE=<mps2-an386|mps2-an500> -DIMAGE=<elf> -DTIMEOUT_S=<s>
#       -DMODE=selftest -DMANIFEST=<fx_vectors.txt>
#       -DMODE=fault -DEXPECT_EXIT=<status>
#       -P run_qemu_image.cmake
#
# Runs an MCU image under QEMU the way `./haptos run mcu` does (UART0 on stdout, semihosting exit
# as QEMU's exit status) and judges both what it printed and how it ended:
#   selftest: exit status 0; a PASS line for every function of the manifest, no other function
#             line; the last line "selftest: N passed, 0 failed" with N = the number of functions.
#   fault:    exit status EXPECT_EXIT, the probe's banner (kept in .data) and a fault report
#             naming HardFault and its cause.
cmake_minimum_required(VERSION 3.25)  # policies of a script run with -P
foreach(var QEMU MACHINE IMAGE TIMEOUT_S MODE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_qemu_image: -D${var}=... is required")
  endif()
endforeach()
if(NOT EXISTS ${IMAGE})
  message(FATAL_ERROR "run_qemu_image: ${IMAGE} does not exist (build the image first)")
endif()

execute_process(
  COMMAND ${QEMU} -M ${MACHINE} -nographic -monitor none -serial stdio -icount shift=5
          -semihosting-config enable=on,target=native -kernel ${IMAGE}
  TIMEOUT ${TIMEOUT_S}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}")
if(errors)
  message("qemu stderr:\n${errors}")
endif()

set(failures "")
macro(fail text)
  list(APPEND failures "${text}")
endmacro()

# The UART sends CR LF; judge the lines without the CR.
string(REPLACE "\r" "" output "${output}")
string(REPLACE ";" "," output "${output}")
string(REPLACE "\n" ";" lines "${output}")
list(FILTER lines EXCLUDE REGEX "^[ \t]*$")

if(MODE STREQUAL "selftest")
  if(NOT status STREQUAL "0")
    fail("QEMU exit status is '${status}', not 0 (pass)")
  endif()
  if(NOT DEFINED MANIFEST OR NOT EXISTS "${MANIFEST}")
    message(FATAL_ERROR "run_qemu_image: -DMANIFEST=<fx_vectors.txt> is required and must exist")
  endif()
  file(STRINGS ${MANIFEST} functions)
  # EXTRA_CHECKS: "|"-separated checks that are not fx vector sets, e.g. robot.puma560|robot.ur5e
  string(REPLACE "|" ";" extra_checks "${EXTRA_CHECKS}")
  list(APPEND functions ${extra_checks})
  list(LENGTH functions function_count)
  if(function_count EQUAL 0)
    fail("the manifest ${MANIFEST} lists no functions")
  endif()

  set(reported 0)
  foreach(line IN LISTS lines)
    if(line MATCHES "^(fx|robot|servo)\\.")
      math(EXPR reported "${reported} + 1")
      if(NOT line MATCHES "  PASS$")
        fail("not a pass: ${line}")
      endif()
    endif()
  endforeach()
  foreach(name IN LISTS functions)
    string(REPLACE "." "\\." name_re "${name}")
    set(found FALSE)
    foreach(line IN LISTS lines)
      if(line MATCHES "^${name_re} .*  PASS$")
        set(found TRUE)
      endif()
    endforeach()
    if(NOT found)
      fail("no PASS line for ${name}")
    endif()
  endforeach()
  if(NOT reported EQUAL function_count)
    fail("${reported} function lines reported, the manifest lists ${function_count}")
  endif()
  if(NOT output MATCHES "# note: [^\n]*QEMU")
    fail("the report header does not say that cycle counts under QEMU are not real")
  endif()
  list(GET lines -1 last)
  if(NOT last STREQUAL "selftest: ${function_count} passed, 0 failed")
    fail("the last line is '${last}', not 'selftest: ${function_count} passed, 0 failed'")
  endif()
elseif(MODE STREQUAL "fault")
  if(NOT status STREQUAL "${EXPECT_EXIT}")
    fail("QEMU exit status is '${status}', not ${EXPECT_EXIT} (the fault status)")
  endif()
  # The banner is initialised data: its text shows that .data was copied at reset.
  foreach(expected "hardfault probe: executing UDF" "FAULT: exception 3 \\(HardFault\\)"
                   "CFSR bits: UNDEFINSTR" "HFSR bits: FORCED" "PC=0x[0-9A-F]+")
    if(NOT output MATCHES "${expected}")
      fail("the fault report lacks '${expected}'")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "run_qemu_image: MODE must be selftest or fault, not '${MODE}'")
endif()

if(failures)
  string(JOIN "\n  " report ${failures})
  message(FATAL_ERROR "${IMAGE} on ${MACHINE}:\n  ${report}")
endif()
message(STATUS "${MACHINE}: ${IMAGE} ${MODE} run as expected (exit status ${status})")
