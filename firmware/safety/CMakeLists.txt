# The safety supervisor (issue 4): an explicit state machine with every check, latched fault codes
# and a static event log. It uses the robot library's joint formats (header only, no link).
haptos_firmware_library(haptos_safety
  SOURCES
    src/checks.cpp
    src/command_shaping.cpp
    src/event_log.cpp
    src/singularity.cpp
    src/supervisor.cpp
  DEPS haptos::shared)
target_include_directories(haptos_safety PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                ${PROJECT_SOURCE_DIR}/firmware/robot/include)
