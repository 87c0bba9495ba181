# Tests of firmware/app's servo model per robot (label unit): the limits it derives from the
# generated models, and servo_step end-to-end on the PUMA 560 with it (tools, workspace box,
# singularity fields and faults). The servo check's expected torques against the double twin need
# the twin's loader, hence the build machine only.
haptos_test(app_servo_config_test
  SOURCES servo_config_test.cpp servo_puma_test.cpp
  DEPS haptos_servo_config
  LABELS unit)
# The self-test's servo check constants (servo_check.hpp): the pose and the twin's torques.
target_include_directories(app_servo_config_test PRIVATE
  ${PROJECT_SOURCE_DIR}/firmware/selftest/include)

if(HAPTOS_PLATFORM STREQUAL "host")
  haptos_test(app_servo_check_reference_test
    SOURCES servo_check_reference_test.cpp
    DEPS haptos_model haptos::shared
    LABELS unit)
  # The constants only (servo_check.hpp), not the self-test library and its platform hooks.
  target_include_directories(app_servo_check_reference_test PRIVATE
    ${PROJECT_SOURCE_DIR}/firmware/selftest/include)
  target_compile_definitions(app_servo_check_reference_test PRIVATE
    HAPTOS_MODELS_DIR="${PROJECT_SOURCE_DIR}/shared/models")
endif()
