# The fixed-point self-test (a firmware library), its report formatter, and the target main of the
# self-test image. The expected values come from haptos-fxvectors (host/tools/fxvectors), run on the
# build machine at build time.

# Integer / hex / fixed-point text without printf; also used by the boards' fault reports.
haptos_firmware_library(haptos_selftest_text SOURCES src/text.cpp)
target_include_directories(haptos_selftest_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

set(_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(HAPTOS_FX_VECTORS_HEADER ${_generated_dir}/haptos/selftest/fx_vectors.hpp)
# Names of the functions the vectors cover, one a line: the on-target test checks each one PASSes.
set(HAPTOS_FX_VECTORS_MANIFEST ${_generated_dir}/fx_vectors.txt)
set_property(GLOBAL PROPERTY HAPTOS_FX_VECTORS_MANIFEST ${HAPTOS_FX_VECTORS_MANIFEST})

haptos_native_tool(_fxvectors haptos-fxvectors)
# In cross builds the tool is built by another CMake tree; its sources still retrigger the run.
file(GLOB _fxvectors_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/host/tools/fxvectors/*.cpp
     ${PROJECT_SOURCE_DIR}/host/tools/fxvectors/*.hpp)
add_custom_command(
  OUTPUT ${HAPTOS_FX_VECTORS_HEADER} ${HAPTOS_FX_VECTORS_MANIFEST}
  COMMAND ${_fxvectors} --header ${HAPTOS_FX_VECTORS_HEADER}
          --manifest ${HAPTOS_FX_VECTORS_MANIFEST}
  DEPENDS ${_fxvectors_DEPENDS} ${_fxvectors_sources}
  COMMENT "Generating fixed-point self-test vectors (double-precision expectations)"
  VERBATIM)

# The servo check (servo_check.hpp) links the runtime, the tools and the servo model per robot
# into the image; its report line names are listed for the image's judge (tests/cross).
set_property(GLOBAL PROPERTY HAPTOS_SERVO_CHECKS servo.puma560.gravity)
haptos_firmware_library(haptos_selftest
  SOURCES src/check.cpp src/selftest.cpp src/fx_checks.cpp src/servo_check.cpp
          ${HAPTOS_FX_VECTORS_HEADER}
  DEPS haptos_selftest_text haptos::shared haptos_robot haptos_servo_config)
target_include_directories(haptos_selftest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                  ${_generated_dir})

# main() of the self-test image (boards/mps2-*): board independent, linked by the MCU images.
haptos_firmware_library(haptos_selftest_main SOURCES selftest_main.cpp DEPS haptos_selftest)
