# Image checks (label cross), as CMake scripts run through haptos_script_test:
#   cross.no_allocator            every firmware library and, in MCU builds, every linked image:
#                                 no allocator, no exception runtime (DESIGN §3)
#   cross.no_allocator_rejects    the same check fed an object that allocates must reject it
#   MCU builds only:
#   cross.qemu_selftest           the self-test image under QEMU: every function PASS, exit 0
#   cross.qemu_selftest_rejects   the same judge given the fault probe's run must reject it
#   cross.qemu_hardfault          the fault-probe image: fault report and the fault exit status
#   cross.image_budget_rejects    the size check must fail an image given budgets it exceeds

# --- no allocator ----------------------------------------------------------------------------
get_property(_firmware_libs GLOBAL PROPERTY HAPTOS_FIRMWARE_LIBS)
get_property(_images GLOBAL PROPERTY HAPTOS_MCU_IMAGES)
if(HAPTOS_PLATFORM STREQUAL "mcu")
  # The fault probe is an image too; it is defined below, so add it to the scan by name here.
  list(APPEND _images haptos-fw-${HAPTOS_BOARD}-hardfault-probe)
endif()
set(_scan "")
foreach(_target IN LISTS _firmware_libs _images)
  string(APPEND _scan "$<TARGET_FILE:${_target}>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/no_allocator_scan.txt CONTENT "${_scan}")
haptos_script_test(cross.no_allocator
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
          -DFILE_LIST=${CMAKE_CURRENT_BINARY_DIR}/no_allocator_scan.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator.cmake
  LABELS cross)

haptos_host_library(haptos_allocating_fixture SOURCES fixtures/allocating_fixture.cpp)
# The offending object as nm names it: archive:member (.o on Linux, .obj for the bare-metal target).
set(_offender "haptos_allocating_fixture\\.a:allocating_fixture\\.cpp\\.o(bj)?")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/allocating_fixture_scan.txt
     CONTENT "$<TARGET_FILE:haptos_allocating_fixture>\n")
haptos_script_test(cross.no_allocator_rejects
  COMMAND ${CMAKE_COMMAND}
          "-DEXPECT_0=${_offender}: references malloc \\(C heap allocator\\)"
          "-DEXPECT_1=${_offender}: references _Znw[jm] \\(operator new\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake --
          ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
          -DFILE_LIST=${CMAKE_CURRENT_BINARY_DIR}/allocating_fixture_scan.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator.cmake
  LABELS cross)

if(NOT HAPTOS_PLATFORM STREQUAL "mcu")
  return()
endif()

# --- the images under QEMU ---------------------------------------------------------------------
find_program(HAPTOS_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED
  DOC "runs the MCU images (apt-get install qemu-system-arm)")
# A run takes well under a second; the bound only stops a hung image.
set(_qemu_timeout_s 60)
get_property(_manifest GLOBAL PROPERTY HAPTOS_FX_VECTORS_MANIFEST)
# The self-test image also runs firmware/robot's model check, one "robot.<name>" line per model.
get_property(_robots GLOBAL PROPERTY HAPTOS_ROBOT_MODELS)
list(TRANSFORM _robots PREPEND robot.)
# ... and the servo checks (firmware/selftest servo_check.hpp), one line each.
get_property(_servo_checks GLOBAL PROPERTY HAPTOS_SERVO_CHECKS)
string(JOIN "|" _extra_checks ${_robots} ${_servo_checks})
# kExitStatusFault of boards/mps2-common/include/haptos/boards/mps2/board.hpp
set(_fault_exit_status 3)

haptos_script_test(cross.qemu_selftest
  COMMAND ${CMAKE_COMMAND} -DQEMU=${HAPTOS_QEMU_SYSTEM_ARM} -DMACHINE=${HAPTOS_BOARD}
          -DIMAGE=$<TARGET_FILE:haptos-fw-${HAPTOS_BOARD}> -DTIMEOUT_S=${_qemu_timeout_s}
          -DMODE=selftest -DMANIFEST=${_manifest} "-DEXTRA_CHECKS=${_extra_checks}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu_image.cmake
  LABELS cross TIMEOUT 120)

if(NOT COMMAND haptos_mps2_image)
  message(FATAL_ERROR "tests/cross: the MCU checks know the MPS2 boards only, not ${HAPTOS_BOARD}")
endif()
haptos_mps2_image(haptos-fw-${HAPTOS_BOARD}-hardfault-probe SOURCES hardfault_probe.cpp)
haptos_script_test(cross.qemu_hardfault
  COMMAND ${CMAKE_COMMAND} -DQEMU=${HAPTOS_QEMU_SYSTEM_ARM} -DMACHINE=${HAPTOS_BOARD}
          -DIMAGE=$<TARGET_FILE:haptos-fw-${HAPTOS_BOARD}-hardfault-probe>
          -DTIMEOUT_S=${_qemu_timeout_s} -DMODE=fault -DEXPECT_EXIT=${_fault_exit_status}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu_image.cmake
  LABELS cross TIMEOUT 120)

# The self-test judge must reject a run that is not a passing self-test: the fault probe's.
haptos_script_test(cross.qemu_selftest_rejects
  COMMAND ${CMAKE_COMMAND}
          "-DEXPECT_0=QEMU exit status is '${_fault_exit_status}', not 0"
          "-DEXPECT_1=0 function lines reported"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake --
          ${CMAKE_COMMAND} -DQEMU=${HAPTOS_QEMU_SYSTEM_ARM} -DMACHINE=${HAPTOS_BOARD}
          -DIMAGE=$<TARGET_FILE:haptos-fw-${HAPTOS_BOARD}-hardfault-probe>
          -DTIMEOUT_S=${_qemu_timeout_s} -DMODE=selftest -DMANIFEST=${_manifest} "-DEXTRA_CHECKS=${_extra_checks}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu_image.cmake
  LABELS cross TIMEOUT 120)

# The budget check of every image (boards/mps2-common/cmake/check_image_size.cmake), given budgets
# of 1 KiB flash and 1 KiB RAM that the self-test image exceeds, must fail and say why.
set(_tiny 1024)  # bytes
set(_over_flash "flash \\(text \\+ data\\) [0-9]+ bytes exceeds the flash budget of ${_tiny}")
set(_over_ram "RAM \\(data \\+ bss \\+ stack\\) [0-9]+ bytes exceeds the RAM budget of ${_tiny}")
haptos_script_test(cross.image_budget_rejects
  COMMAND ${CMAKE_COMMAND}
          "-DEXPECT_0=${_over_flash}" "-DEXPECT_1=${_over_ram}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake --
          ${CMAKE_COMMAND} -DSIZE_TOOL=${CMAKE_SIZE}
          -DIMAGE=$<TARGET_FILE:haptos-fw-${HAPTOS_BOARD}>
          -DFLASH_LIMIT_BYTES=${_tiny} -DRAM_LIMIT_BYTES=${_tiny}
          -P ${PROJECT_SOURCE_DIR}/boards/mps2-common/cmake/check_image_size.cmake
  LABELS cross)
