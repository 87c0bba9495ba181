# The servo model per robot (tools, robot model, limits, estimator constants for a robot and rate):
# what the firmware process and the self-test image hand to servo_step (brief item 6).
haptos_firmware_library(haptos_servo_config
  SOURCES
    src/servo_config.cpp
  DEPS haptos_tools haptos_runtime haptos_robot
       haptos_tool_phantom
       haptos_tool_coupling
       haptos_tool_dumbbell
       haptos_tool_shift
       haptos_tool_torus)
target_include_directories(haptos_servo_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The platform-independent servo cycle (app.hpp): board.read → servo_step → board.write →
# control → telemetry/events. Used by the firmware process (boards/linux) and MCU images.
haptos_firmware_library(haptos_app
  SOURCES
    src/app.cpp
  DEPS haptos_runtime)
# board.hpp directly (not haptos_board_api): MCU builds do not add boards/common.
target_include_directories(haptos_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             ${PROJECT_SOURCE_DIR}/boards/common/include)
