# UDP helpers shared by the firmware process and the sim board (udp://host:port parsing, one
# datagram endpoint, wire frames over it) and the generic sim-link board (`--board sim@HOST:PORT`).
# POSIX; firmware rules (no exceptions, no RTTI) because the firmware process's cycle runs it.
haptos_firmware_library(haptos_sim_link
  SOURCES
    src/udp_url.cpp
    src/udp_socket.cpp
    src/sim_link_board.cpp
  DEPS haptos_board_api haptos::shared)
target_include_directories(haptos_sim_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
