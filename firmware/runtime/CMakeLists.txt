# The servo runtime core (issue 4): servo_step = estimate → tool → supervisor, the estimator, the
# static tool table with the idle tool, control handling, telemetry and event frames.
haptos_firmware_library(haptos_runtime
  SOURCES
    src/control.cpp
    src/estimator.cpp
    src/idle_tool.cpp
    src/servo.cpp
    src/tool.cpp
  DEPS haptos_safety haptos_robot haptos::shared)
target_include_directories(haptos_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
