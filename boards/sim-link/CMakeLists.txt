# UDP helpers shared by the firmware process and the sim board (udp://host:port parsing, one
# datagram endpoint, wire frames over it), the generic sim-link board (`--board sim@HOST:PORT`) and
# PortLink, the register window over the sim link that the TRC and PHANToM sim-link ports share.
# POSIX; firmware rules (no exceptions, no RTTI) because the firmware process's cycle runs it.
haptos_firmware_library(haptos_sim_link
  SOURCES
    src/udp_url.cpp
    src/udp_socket.cpp
    src/sim_link_board.cpp
    src/port_link.cpp
  DEPS haptos_board_api haptos::shared)
target_include_directories(haptos_sim_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
