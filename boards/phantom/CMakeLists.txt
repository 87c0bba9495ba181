# PHANToM 1.0A: drive tables and fixed-point conversions, the motor thermal model, the card's
# register map and the PhantomBoard over a memory-mapped register window (firmware side:
# haptos_phantom_core), its sim-link port (haptos_phantom_sim), and the optional OpenHaptics HD
# board, compiled only where HD/hd.h exists.
haptos_firmware_library(haptos_phantom_core
  SOURCES src/conversions.cpp src/thermal.cpp src/mmio_port.cpp src/phantom_board.cpp
  DEPS haptos::shared haptos_board_api haptos_robot haptos_safety)
target_include_directories(haptos_phantom_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The sim-link port (the card as the sim board emulates it, over boards/sim-link's UDP) and
# haptos-fw's phantom:sim@HOST:PORT board (POSIX: host side).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  haptos_host_library(haptos_phantom_sim
    SOURCES src/sim_link_port.cpp
    DEPS haptos_phantom_core haptos_sim_link)
endif()

# OpenHaptics (3D Systems): the HD API header and library. Not packaged for Debian; absent on the
# build machines, so this backend is normally skipped (a status line says so).
find_path(HAPTOS_OPENHAPTICS_INCLUDE_DIR HD/hd.h)
find_library(HAPTOS_OPENHAPTICS_HD_LIBRARY HD)
if(HAPTOS_OPENHAPTICS_INCLUDE_DIR AND HAPTOS_OPENHAPTICS_HD_LIBRARY AND NOT HAPTOS_PLATFORM STREQUAL "mcu")
  haptos_host_library(haptos_phantom_hd
    SOURCES src/hd_board.cpp
    DEPS haptos_phantom_core ${HAPTOS_OPENHAPTICS_HD_LIBRARY})
  target_include_directories(haptos_phantom_hd PUBLIC ${HAPTOS_OPENHAPTICS_INCLUDE_DIR})
  message(STATUS "haptos: OpenHaptics HD found, building the PHANToM HD board")
else()
  message(STATUS "haptos: OpenHaptics HD/hd.h not found, PHANToM HD board not built")
endif()
